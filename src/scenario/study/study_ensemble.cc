// Ensemble studies: which member a trial is, and the perturbed starts.
#include <algorithm>
#include <random>

#include "mm/scenario/study/study.h"
#include "scenario/study/unit_uniform.h"

namespace mm::scenario {
namespace {

// A double in [-1, 1).
double Symmetric(std::mt19937_64& rng) { return 2.0 * UnitUniform(rng) - 1.0; }

int NumVariants(const StudyEnsemble& e) { return std::max<int>(1, static_cast<int>(e.variants.size())); }

}  // namespace

int StudyEnsemble::size() const {
  return NumVariants(*this) * static_cast<int>(seeds.size()) * std::max(1, starts);
}

EnsembleMember MemberOf(const StudyEnsemble& e, int index) {
  const int starts = std::max(1, e.starts);
  const int per_variant = static_cast<int>(e.seeds.size()) * starts;
  EnsembleMember m;
  m.variant = index / per_variant;
  m.seed = e.seeds[static_cast<std::size_t>(index % per_variant / starts)];
  m.start = index % starts;
  return m;
}

void PerturbStart(std::uint64_t seed, int index, double dm, double drad, RobotStart* start) {
  if (index == 0) return;
  // One stream per (seed, index); the constant keeps the stream apart from the sim's noise.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), 0x9e3779b9u};
  std::mt19937_64 rng(seq);
  start->base.x() += dm * Symmetric(rng);
  start->base.y() += dm * Symmetric(rng);
  start->base.z() += drad * Symmetric(rng);
  for (int i = 0; i < start->arm.size(); ++i) start->arm[i] += drad * Symmetric(rng);
}

}  // namespace mm::scenario
