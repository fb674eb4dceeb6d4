#include "contact_pairs.h"

#include <algorithm>
#include <utility>

namespace mm::sim::detail {
namespace {

// MuJoCo's broadphase filter on a body pair (engine_collision_driver.c, filterBodyPair): bodies
// welded together never collide, nor (by default) a weld and its weld parent, except the world.
bool BodiesMayCollide(const mjModel* m, int b1, int b2) {
  const int w1 = m->body_weldid[b1], w2 = m->body_weldid[b2];
  if (w1 == w2) return false;
  const int parent1 = m->body_weldid[m->body_parentid[w1]];
  const int parent2 = m->body_weldid[m->body_parentid[w2]];
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  if (filter_parent && w1 != 0 && w2 != 0 && (w1 == parent2 || w2 == parent1)) return false;
  return true;
}

bool BitmasksMatch(const mjModel* m, int g1, int g2) {
  return (m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
         (m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

// A name a <pair> can refer to as is: not empty, nothing to escape in an attribute.
bool Referable(const char* name) {
  if (name == nullptr || *name == '\0') return false;
  for (const char* c = name; *c; ++c) {
    if (*c == '&' || *c == '<' || *c == '>' || *c == '"' || *c == '\'') return false;
  }
  return true;
}

}  // namespace

std::vector<GeomPair> DynamicGeomPairs(const mjModel* m) {
  std::vector<GeomPair> pairs;
  // Body pairs in signature order (b1 < b2), then each body's geoms in id order: the order in
  // which mj_collision walks the broadphase's sorted pairs, so contacts keep their places.
  for (int b1 = 0; b1 < m->nbody; ++b1) {
    for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
      if (m->body_geomnum[b1] == 0 || m->body_geomnum[b2] == 0) continue;
      if (!BodiesMayCollide(m, b1, b2)) continue;
      const int end1 = m->body_geomadr[b1] + m->body_geomnum[b1];
      const int end2 = m->body_geomadr[b2] + m->body_geomnum[b2];
      for (int g1 = m->body_geomadr[b1]; g1 < end1; ++g1) {
        for (int g2 = m->body_geomadr[b2]; g2 < end2; ++g2) {
          if (BitmasksMatch(m, g1, g2)) pairs.push_back({g1, g2});
        }
      }
    }
  }
  return pairs;
}

bool MatchDynamicDetection(mjModel* m) {
  const std::vector<GeomPair> pairs = DynamicGeomPairs(m);
  if (static_cast<int>(pairs.size()) != m->npair) return false;
  std::vector<GeomPair> compiled(pairs.size());
  for (int i = 0; i < m->npair; ++i) compiled[i] = {m->pair_geom1[i], m->pair_geom2[i]};
  auto key = [](const GeomPair& p) { return std::make_pair(p.geom1, p.geom2); };
  auto less = [&](const GeomPair& a, const GeomPair& b) { return key(a) < key(b); };
  std::vector<GeomPair> want = pairs;
  std::sort(compiled.begin(), compiled.end(), less);
  std::sort(want.begin(), want.end(), less);
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (key(compiled[i]) != key(want[i])) return false;
  }
  for (int i = 0; i < m->npair; ++i) {
    m->pair_geom1[i] = pairs[i].geom1;
    m->pair_geom2[i] = pairs[i].geom2;
    // The compiler's signature (only mjCOL_ALL's merge reads it; kept consistent).
    m->pair_signature[i] =
        ((m->geom_bodyid[pairs[i].geom1] + 1) << 16) + m->geom_bodyid[pairs[i].geom2] + 1;
  }
  for (int i = 0; i < m->npair; ++i) {
    int g1 = m->pair_geom1[i], g2 = m->pair_geom2[i];
    if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);  // the engine's order
    m->pair_margin[i] = std::max(m->geom_margin[g1], m->geom_margin[g2]);
    m->pair_gap[i] = std::max(m->geom_gap[g1], m->geom_gap[g2]);
    mjtNum* friction = m->pair_friction + 5 * i;
    mjtNum* solref = m->pair_solref + mjNREF * i;
    mjtNum* solimp = m->pair_solimp + mjNIMP * i;
    if (m->geom_priority[g1] != m->geom_priority[g2]) {
      const int g = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
      m->pair_dim[i] = m->geom_condim[g];
      for (int k = 0; k < 3; ++k) friction[2 * k] = m->geom_friction[3 * g + k];
      mju_copy(solref, m->geom_solref + mjNREF * g, mjNREF);
      mju_copy(solimp, m->geom_solimp + mjNIMP * g, mjNIMP);
    } else {
      m->pair_dim[i] = std::max(m->geom_condim[g1], m->geom_condim[g2]);
      for (int k = 0; k < 3; ++k) {
        friction[2 * k] = std::max(m->geom_friction[3 * g1 + k], m->geom_friction[3 * g2 + k]);
      }
      const mjtNum s1 = m->geom_solmix[g1], s2 = m->geom_solmix[g2];
      mjtNum mix = 0.5;  // both below mjMINVAL
      if (s1 >= mjMINVAL && s2 >= mjMINVAL) {
        mix = s1 / (s1 + s2);
      } else if (s1 < mjMINVAL && s2 >= mjMINVAL) {
        mix = 0.0;
      } else if (s1 >= mjMINVAL) {
        mix = 1.0;
      }
      const mjtNum* ref1 = m->geom_solref + mjNREF * g1;
      const mjtNum* ref2 = m->geom_solref + mjNREF * g2;
      if (ref1[0] > 0 && ref2[0] > 0) {
        // MuJoCo's own scale-and-add: the rounding of the engine's mix (no fused multiply-add).
        mju_scl(solref, ref1, mix, mjNREF);
        mju_addToScl(solref, ref2, 1 - mix, mjNREF);
      } else {
        for (int k = 0; k < mjNREF; ++k) solref[k] = std::min(ref1[k], ref2[k]);
      }
      mju_scl(solimp, m->geom_solimp + mjNIMP * g1, mix, mjNIMP);
      mju_addToScl(solimp, m->geom_solimp + mjNIMP * g2, 1 - mix, mjNIMP);
    }
    friction[1] = friction[0];  // 5D friction: tangent, tangent, spin, roll, roll
    friction[3] = friction[4];
  }
  return true;
}

std::string ExplicitPairsXml(const mjModel* m) {
  // The model's own choice of detection (the default is mjCOL_ALL) and its own pairs stay.
  if (m->opt.collision != mjCOL_ALL || m->npair > 0 || m->nexclude > 0) return "";
  const std::vector<GeomPair> pairs = DynamicGeomPairs(m);
  if (pairs.size() > kMaxExplicitPairs) return "";
  std::string out = "<contact>\n";
  for (const GeomPair& p : pairs) {
    const char* n1 = mj_id2name(m, mjOBJ_GEOM, p.geom1);
    const char* n2 = mj_id2name(m, mjOBJ_GEOM, p.geom2);
    if (!Referable(n1) || !Referable(n2)) return "";
    out += "  <pair geom1=\"" + std::string(n1) + "\" geom2=\"" + n2 + "\"/>\n";
  }
  return out + "</contact>\n";
}

}  // namespace mm::sim::detail
