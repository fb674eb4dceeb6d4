#include "scenario/robot/robot_reader.h"

#include <algorithm>
#include <system_error>

namespace mm::scenario::detail {

namespace fs = std::filesystem;

const std::vector<std::string> kOptionalRobotKeys = {"doc",
                                                     "curated_mjcf",
                                                     "base.riser_radius_m",
                                                     "base.track_m",
                                                     "base.effort_limit",
                                                     "ft_sensor",
                                                     "lidar",
                                                     "homes"};

void RobotReader::Read(const YAML::Node& root, sim::RobotSpec* out) {
  auto fields = [out](auto& a) { sim::Fields(a, *out); };
  if (!root.IsMap()) r_.Expected(root, "", "a robot file: a map of keys");
  ReadMap(root, "", fields);
}

void RobotReader::Number(const char* key, double* out, const NumberSpec& spec) {
  if (Mine(key)) *out = r_.Number(Value(), Here(), spec.range);
}

void RobotReader::String(const char* key, std::string* out, const char*) {
  if (Mine(key)) *out = r_.String(Value(), Here());
}

void RobotReader::Path(const char* key, std::string* out, const char*) {
  if (!Mine(key)) return;
  const std::string file = r_.String(Value(), Here());
  if (file.empty()) {
    out->clear();
    return;
  }
  fs::path p(file);
  if (p.is_relative()) p = (dir_ / p).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    r_.Fail(Value(), Here(),
            "expected an existing file, found " + Quote(file) + " (" + p.string() + ")");
  }
  *out = p.string();
}

void RobotReader::Numbers(const char* key, std::vector<double>* out, const VectorSpec& spec) {
  if (!Mine(key)) return;
  const YAML::Node& n = Value();
  const std::string path = Here();
  if (!n.IsSequence() || n.size() > 64) {
    r_.Expected(n, path, "a list of at most 64 numbers (each " + spec.range.Describe() + ")");
  }
  out->clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string element = IndexPath(path, static_cast<int>(i));
    r_.RecordMark(element, n[i].Mark());
    out->push_back(r_.Number(n[i], element, spec.range));
  }
}

void RobotReader::CheckList(const YAML::Node& n, const std::string& path,
                            const ListSpec& spec) const {
  if (!n.IsSequence()) r_.Expected(n, path, spec.expected);
  r_.CheckListLength(n, path, spec.max_items, spec.item_what, "a robot file's limit");
}

void RobotReader::RequireKeys(const YAML::Node& n, const std::string& path,
                              const Keys& keys) const {
  for (std::string_view k : keys) {
    const std::string key_path = ChildPath(path, k);
    if (n[std::string(k)]) continue;
    if (std::find(kOptionalRobotKeys.begin(), kOptionalRobotKeys.end(), key_path) !=
        kOptionalRobotKeys.end()) {
      continue;
    }
    // A list item's keys are required whatever its index ("homes[2].q").
    r_.Fail(n, path.empty() ? std::string(k) : path,
            "expected the key '" + std::string(k) +
                "', found none (a robot file gives every "
                "key but " +
                Join(kOptionalRobotKeys) + ")");
  }
}

}  // namespace mm::scenario::detail
