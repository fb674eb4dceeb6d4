#include "study_manifest.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "mm/scenario/output/csv.h"
#include "mm/sim/world.h"

#ifndef MMSIM_VERSION
#define MMSIM_VERSION "0.1.0"
#endif
#ifndef MMSIM_GIT_COMMIT
#define MMSIM_GIT_COMMIT "unknown"
#endif

namespace mm::cli {

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", c);
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Fnv1a64Hex(const std::string& text) {
  unsigned long long h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", h);
  return hex;
}

std::string ReadFileText(const std::string& path, bool* readable) {
  std::ifstream in(path, std::ios::binary);
  if (readable != nullptr) *readable = static_cast<bool>(in);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return text.str();
}

std::string FileHash(const std::string& path) {
  bool readable = false;
  const std::string text = ReadFileText(path, &readable);
  return readable ? Fnv1a64Hex(text) : "";
}

TrialManifest ThisBuildManifest() {
  TrialManifest m;
  m.mmsim_version = MMSIM_VERSION;
  m.git_commit = MMSIM_GIT_COMMIT;
  m.mujoco_version = sim::World::MujocoVersion();
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) m.host = host;
  return m;
}

void WriteManifest(const std::string& dir, const TrialManifest& m) {
  std::ostringstream o;
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.3f", m.wall_time_s);
  o << "{\n  \"trial\": " << m.trial << ",\n  \"name\": " << JsonString(m.name)
    << ",\n  \"seed\": " << m.seed << ",\n  \"status\": " << JsonString(m.status)
    << ",\n  \"error\": " << JsonString(m.error) << ",\n  \"mmsim_version\": " << JsonString(m.mmsim_version)
    << ",\n  \"git_commit\": " << JsonString(m.git_commit)
    << ",\n  \"mujoco_version\": " << JsonString(m.mujoco_version)
    << ",\n  \"scenario_hash\": " << JsonString(m.scenario_hash)
    << ",\n  \"metrics_hash\": " << JsonString(m.metrics_hash) << ",\n  \"host\": " << JsonString(m.host)
    << ",\n  \"wall_time_s\": " << wall << ",\n  \"values\": {";
  for (std::size_t i = 0; i < m.values.size(); ++i) {
    o << (i ? ",\n" : "\n") << "    " << JsonString(m.values[i].first) << ": "
      << JsonString(m.values[i].second);
  }
  o << (m.values.empty() ? "}\n}\n" : "\n  }\n}\n");
  scenario::WriteFileAtomically(dir + "/manifest.json", o.str());
}

std::optional<TrialManifest> ReadManifest(const std::string& dir) {
  try {
    const YAML::Node n = YAML::LoadFile(dir + "/manifest.json");  // JSON is YAML
    TrialManifest m;
    m.trial = n["trial"].as<int>();
    m.name = n["name"].as<std::string>();
    m.seed = n["seed"].as<unsigned long long>();
    m.status = n["status"].as<std::string>();
    m.error = n["error"].as<std::string>();
    m.mmsim_version = n["mmsim_version"].as<std::string>();
    m.git_commit = n["git_commit"].as<std::string>();
    m.mujoco_version = n["mujoco_version"].as<std::string>();
    m.scenario_hash = n["scenario_hash"].as<std::string>();
    m.metrics_hash = n["metrics_hash"].as<std::string>();
    m.host = n["host"].as<std::string>();
    m.wall_time_s = n["wall_time_s"].as<double>();
    for (const auto& kv : n["values"]) {
      m.values.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
    }
    return m;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace mm::cli
