#include "scenario/schema/scenario_loader.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include "mm/control/limits.h"
#include "mm/control/push.h"
#include "mm/control/tasks.h"
#include "mm/scenario/experiment/run_configs.h"
#include "mm/sim/world.h"
#include "scenario/schema/scenario_fields.h"

namespace mm::scenario::detail {

namespace fs = std::filesystem;

namespace {

// The default scenario name: the file stem ("paper/fig8.yaml" -> "fig8"); "scenario" for a
// source that is not a path ("<string>").
std::string DefaultName(const std::string& source) {
  if (source.empty() || source.front() == '<') return "scenario";
  return fs::path(source).stem().string();
}

// Whether the (overridden) file gives section.key.
bool Given(const YAML::Node& root, const char* section, const char* key) {
  if (!root.IsMap()) return false;
  const YAML::Node s = root[section];
  return s && s.IsMap() && s[key];
}

}  // namespace

// ---- The archive --------------------------------------------------------------------------------

void Loader::Number(const char* key, double* out, const NumberSpec& spec) {
  if (!Mine(key)) return;
  const std::string path = Here();
  const double v = spec.limit.IsSet() ? r_.Number(Value(), path, spec.range, spec.limit)
                                      : r_.Number(Value(), path, spec.range);
  if (spec.check) {
    if (const std::string expected = spec.check(v); !expected.empty()) {
      r_.Expected(Value(), path, expected);
    }
  }
  *out = v;
  if (spec.mirror) *spec.mirror = v;
}

void Loader::Integer(const char* key, int* out, const IntSpec& spec) {
  if (!Mine(key)) return;
  const std::string path = Here();
  const long long v = r_.Integer(Value(), path, spec.lo, spec.hi);
  if (!spec.only.empty() && std::find(spec.only.begin(), spec.only.end(), v) == spec.only.end()) {
    r_.Expected(Value(), path, spec.only_expected);
  }
  *out = static_cast<int>(v);
}

void Loader::Seed(const char* key, std::uint64_t* out, const char*) {
  if (Mine(key)) *out = r_.Unsigned(Value(), Here());
}

void Loader::Bool(const char* key, bool* out, const char*) {
  if (Mine(key)) *out = r_.Bool(Value(), Here());
}

void Loader::OptionalBool(const char* key, std::optional<bool>* out, bool, const char*,
                          const char*) {
  if (!Mine(key)) return;
  if (Value().IsNull()) {
    out->reset();
  } else {
    *out = r_.Bool(Value(), Here());
  }
}

void Loader::String(const char* key, std::string* out, const char*) {
  if (Mine(key)) *out = r_.String(Value(), Here());
}

void Loader::Path(const char* key, std::string* out, const char*) {
  if (!Mine(key)) return;
  const std::string path = Here();
  std::string file = r_.String(Value(), path);
  if (!file.empty()) {
    // Relative to the scenario file, so a scenario and its model can move together; the
    // written scenario.yaml then holds the absolute path and still works from the run dir.
    fs::path p(file);
    if (p.is_relative()) p = fs::absolute(base_dir_ / p).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      r_.Fail(Value(), path,
              "expected an existing MJCF file, found " + Quote(file) +
                  (p.string() != file ? " (" + p.string() + ")" : ""));
    }
    file = p.string();
  }
  *out = file;
}

void Loader::CheckList(const YAML::Node& n, const std::string& path, const ListSpec& spec) const {
  if (!n.IsSequence()) r_.Expected(n, path, spec.expected);
  r_.CheckListLength(n, path, spec.max_items, spec.item_what, kListWhy);
}

void Loader::RequireAll(const YAML::Node& item, const std::string& path, const Keys& keys) const {
  for (std::string_view k : keys) {
    if (item[std::string(k)]) continue;
    const std::string all = keys.size() == 1 ? std::string(keys[0])
                            : keys.size() == 2
                                ? "both " + std::string(keys[0]) + " and " + std::string(keys[1])
                                : "all of " + Join(keys);
    r_.Fail(item, path, "expected " + all + ", found no " + std::string(k));
  }
}

// ---- The whole scenario -------------------------------------------------------------------------

Scenario Loader::Load(const YAML::Node& root, const std::string& default_name) {
  Scenario s;
  s.source = r_.source();
  s.name = default_name;
  PeekRobot(root);
  ReadMap(root, "", [&](auto& a) { ScenarioFields(a, s); });
  DefaultArm(&s.robot);
  CheckRobotSizedKeys(s);
  CheckName(s, root.IsMap() && root["name"]);
  RunValidators(s, root);
  CheckArm(s);
  return s;
}

// The name becomes a folder under --out: keep it to one portable path component.
void Loader::CheckName(const Scenario& s, bool name_given) const {
  const bool name_ok =
      !s.name.empty() && s.name.size() <= 128 && s.name[0] != '.' &&
      s.name.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") == std::string::npos;
  if (name_ok) return;
  const std::string what =
      "a name of letters, digits, '_', '-' and '.' (not starting with '.'; it names the run "
      "folder), found " +
      Quote(s.name);
  if (name_given) r_.FailAt(r_.KeyMark("name"), "name", "expected " + what);
  r_.FailAt(YAML::Mark::null_mark(), "name",
            "the default name (the file stem) is not usable; set 'name:' to " + what);
}

// The mm::control and mm::sim validators are the authority on what the libraries accept; the
// reader enforces their ranges first (from the same constants) to name the key.
void Loader::RunValidators(const Scenario& s, const YAML::Node& root) const {
  // SceneXml (in DeriveRunConfigs) validates the scene: check it first, at its key.
  r_.Validate("environment", [&] { sim::ValidateSceneConfig(s.environment); });
  const RunConfigs run = DeriveRunConfigs(s);
  const control::ControllerConfig& c = run.controller;
  r_.Validate("controller", [&] { control::Validate(c); });
  r_.Validate("controller.bounds", [&] { control::Validate(c.bounds); });
  r_.Validate("controller.Kp", [&] { control::PoseTask task(c.pose); });
  r_.Validate("controller.Kf", [&] { control::AdmittanceTask task(c.admittance); });
  r_.Validate("controller.push", [&] { control::PushTask task(c.push); });
  r_.Validate("controller.obstacles", [&] { control::ObstacleDamper damper(c.obstacles); });
  r_.Validate("controller.joint_limits", [&] { control::JointLimitDamper damper(c.joint_limits); });
  r_.Validate("task.trajectory", [&] { control::ValidateTrajectoryConfig(s.task.trajectory); });
  // The reader leaves one cross-field check to the world: the servo's omega h, reported at the
  // key the user changed.
  const bool servo = Given(root, "sim", "servo_frequency_hz");
  const std::string servo_key = "sim.servo_frequency_hz";
  const bool at_servo = servo && (r_.SetByOverride(servo_key) || !Given(root, "sim", "timestep_s"));
  r_.Validate(at_servo ? servo_key : "sim.timestep_s",
              [&] { sim::ValidateWorldConfig(run.world); });
  r_.Validate("human", [&] { sim::ValidateHumanConfig(s.human); });
  r_.Validate("lidar", [&] { control::Validate(s.lidar.extraction); });
}

Scenario LoadFromText(const std::string& yaml, const std::string& source,
                      const std::vector<std::string>& override_texts, const fs::path& base_dir) {
  std::vector<Override> overrides = ParseOverrides(override_texts, source);
  YAML::Node root = ParseYamlText(yaml, source);
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // empty file
  Loader loader(source, std::move(overrides), base_dir);
  if (root.IsMap()) loader.ApplyOverrides(root);
  return loader.Load(root, DefaultName(source));
}

}  // namespace mm::scenario::detail
