// manifest.json, the record each study trial leaves in its folder: what ran (the mmsim build,
// MuJoCo, the effective scenario's hash, the seed), where and how long, how it ended, and the
// hash of its metrics.csv, so that --resume can tell a complete trial from a torn one.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mm::cli {

struct TrialManifest {
  int trial = 0;
  std::string name;
  unsigned long long seed = 0;
  std::string status;  ///< "ok" or "failed"
  std::string error;   ///< the failure, one line ("" when ok)
  std::string mmsim_version, git_commit, mujoco_version;
  std::string scenario_hash;  ///< Fnv1a64Hex of the effective scenario.yaml text
  std::string metrics_hash;   ///< Fnv1a64Hex of metrics.csv ("" when failed)
  std::string host;
  double wall_time_s = 0.0;
  std::vector<std::pair<std::string, std::string>> values;  ///< the draws: key path, YAML
};

/// 64-bit FNV-1a of `text` as 16 hex digits: a fingerprint against accidents (a changed file,
/// a torn write), not against tampering.
std::string Fnv1a64Hex(const std::string& text);

/// The whole file's text, or "" if it cannot be read (*readable, if given, says which).
std::string ReadFileText(const std::string& path, bool* readable = nullptr);

/// The whole file's Fnv1a64Hex, or "" if it cannot be read.
std::string FileHash(const std::string& path);

/// `s` as a JSON string literal (quotes, backslashes and control characters escaped).
std::string JsonString(const std::string& s);

/// This build's manifest fields: version, git commit (at configure time), MuJoCo, host.
TrialManifest ThisBuildManifest();

/// Writes dir/manifest.json atomically.
void WriteManifest(const std::string& dir, const TrialManifest& m);

/// dir/manifest.json, or nullopt when absent or unreadable (a torn or foreign file).
std::optional<TrialManifest> ReadManifest(const std::string& dir);

}  // namespace mm::cli
