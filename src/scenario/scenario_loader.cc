#include "scenario_loader.h"

#include <filesystem>
#include <sstream>
#include <string>
#include <utility>

#include "mm/control/limits.h"
#include "mm/control/push.h"
#include "mm/control/tasks.h"
#include "mm/sim/world.h"
#include "scenario_loader_limits.h"

namespace mm::scenario::detail {

namespace fs = std::filesystem;

namespace {

const Keys kTopKeys = {"name",       "description", "duration_s", "seed",  "robot",
                       "controller", "task",        "sim",        "noise", "environment",
                       "human",      "outputs",     "lidar"};

// The default scenario name: the file stem ("paper/fig8.yaml" -> "fig8"); "scenario" for a
// source that is not a path ("<string>").
std::string DefaultName(const std::string& source) {
  if (source.empty() || source.front() == '<') return "scenario";
  return fs::path(source).stem().string();
}

}  // namespace

Scenario Loader::Load(const YAML::Node& root, const std::string& default_name,
                      const fs::path& base_dir) {
  Scenario s;
  s.source = source();
  s.name = default_name;
  CheckMap(root, "", kTopKeys);
  bool name_given = false;
  ForEach(root, "", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
    if (key == "name") {
      s.name = String(v, path);
      name_given = true;
    } else if (key == "description") {
      s.description = String(v, path);
    } else if (key == "duration_s") {
      s.duration_s = Number(v, path, kPositive, kRunDuration);
    } else if (key == "seed") {
      s.seed = Unsigned(v, path);
    } else if (key == "robot") {
      LoadRobot(v, &s.robot);
    } else if (key == "controller") {
      LoadController(v, &s.controller);
    } else if (key == "task") {
      LoadTask(v, &s.task);
    } else if (key == "sim") {
      LoadSim(v, base_dir, &s.world);
    } else if (key == "noise") {
      LoadNoise(v, &s.world.noise);
    } else if (key == "outputs") {
      LoadOutputs(v, &s.outputs);
    } else if (key == "environment") {
      LoadEnvironment(v, &s.environment);
    } else if (key == "human") {
      LoadHuman(v, &s.human);
    } else if (key == "lidar") {
      LoadLidar(v, &s.lidar);
    }
  });
  // The lidar's defaults follow the scene and the world's noise switch.
  if (!lidar_enabled_given_) s.lidar.enabled = !s.environment.obstacles.empty();
  if (!lidar_noise_given_) s.lidar.noise = s.world.noise.enabled;
  s.lidar.sensor.noise_enabled = s.lidar.noise;
  s.lidar.sensor.seed = s.seed;

  // The name becomes a folder under --out: keep it to one portable path component.
  const bool name_ok =
      !s.name.empty() && s.name.size() <= 128 && s.name[0] != '.' &&
      s.name.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") == std::string::npos;
  if (!name_ok) {
    const std::string what =
        "a name of letters, digits, '_', '-' and '.' (not starting with '.'; it names the run "
        "folder), found " +
        Quote(s.name);
    if (name_given) {
      FailAt(KeyMark("name"), "name", "expected " + what);
    }
    FailAt(YAML::Mark::null_mark(), "name",
           "the default name (the file stem) is not usable; set 'name:' to " + what);
  }

  s.controller.task = s.task.mode;
  s.world.seed = s.seed;

  // The mm::control validators: the readers above already enforce most of their ranges, but
  // they are the authority on what the controller accepts.
  const control::ControllerConfig& c = s.controller;
  Validate("controller", [&] { control::Validate(c); });
  Validate("controller.bounds", [&] { control::Validate(c.bounds); });
  Validate("controller.Kp", [&] { control::PoseTask task(c.pose); });
  Validate("controller.Kf", [&] { control::AdmittanceTask task(c.admittance); });
  Validate("controller.push", [&] { control::PushTask task(c.push); });
  Validate("controller.obstacles", [&] { control::ObstacleDamper damper(c.obstacles); });
  Validate("controller.joint_limits", [&] { control::JointLimitDamper damper(c.joint_limits); });
  Validate("task.trajectory", [&] { control::ValidateTrajectoryConfig(s.task.trajectory); });
  // The loader's ranges leave one cross-field check to the world: the servo's omega h.
  Validate(ServoBoundKey(), [&] { sim::ValidateWorldConfig(s.world); });
  Validate("environment", [&] { sim::ValidateSceneConfig(s.environment); });
  Validate("human", [&] { sim::ValidateHumanConfig(s.human); });
  Validate("lidar", [&] { control::Validate(s.lidar.extraction); });
  CheckArm(s);
  return s;
}

void Loader::LoadRobot(const YAML::Node& n, RobotStart* robot) {
  CheckMap(n, "robot", {"base", "arm"});
  ForEach(n, "robot", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
    if (key == "base") {
      // x, y (m) and yaw (rad): 10 km is far beyond any scene; at 1e12 m MuJoCo found the
      // inertia singular and the simulation blew up at the first step.
      robot->base = Vector<3>(v, path, Between(-1e4, 1e4));
    } else if (key == "arm") {
      if (v.IsSequence()) {
        robot->arm = Vector<6>(v, path, kAny);
        robot->arm_name.clear();
        return;
      }
      const Keys names(HomeNames().begin(), HomeNames().end());
      if (v.IsScalar()) {
        for (const std::string& home : HomeNames()) {
          if (v.Scalar() == home) {
            robot->arm_name = home;
            robot->arm = HomeArm(home);
            return;
          }
        }
      }
      std::string msg =
          "expected a home name or a list of 6 joint angles (rad), found " + Describe(v);
      if (v.IsScalar()) {
        const std::string hint = Suggest(v.Scalar(), names);
        if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
      }
      Fail(v, path, msg + " [valid: " + Join(names) + "]");
    }
  });
}

// The start must be inside the controller's position limits: the joint dampers assume it,
// and a start outside them is a typo (degrees for radians, a sign) far more often than intent.
void Loader::CheckArm(const Scenario& s) {
  const control::JointLimitDamperConfig& lim = s.controller.joint_limits;
  for (int j = 0; j < 6; ++j) {
    const double q = s.robot.arm[j];
    if (q >= lim.q_min[j] && q <= lim.q_max[j]) continue;
    std::ostringstream msg;
    msg << "expected " << control::InputName(3 + j) << " within the controller's position limits ["
        << FormatNumber(lim.q_min[j]) << ", " << FormatNumber(lim.q_max[j]) << "] rad, found "
        << FormatNumber(q);
    if (!s.robot.arm_name.empty()) {
      msg << " (home '" << s.robot.arm_name << "')";
      FailAt(KeyMark("robot.arm"), "robot.arm", msg.str());
    }
    const std::string path = IndexPath("robot.arm", j);
    FailAt(KeyMark(path), path, msg.str());
  }
}

void Loader::LoadOutputs(const YAML::Node& n, OutputSettings* o) {
  CheckMap(n, "outputs", {"timeseries", "metrics", "timeseries_every"});
  ForEach(n, "outputs", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "timeseries") o->timeseries = Bool(v, p);
    if (k == "metrics") o->metrics = Bool(v, p);
    if (k == "timeseries_every") {
      o->timeseries_every = static_cast<int>(Integer(v, p, 1, 1000000));
    }
  });
}

Scenario LoadFromText(const std::string& yaml, const std::string& source,
                      const std::vector<std::string>& override_texts, const fs::path& base_dir) {
  std::vector<Override> overrides = ParseOverrides(override_texts, source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 0 : e.mark.column + 1;
    std::string where = source;
    if (line > 0) where += ":" + std::to_string(line) + ":" + std::to_string(column);
    throw ScenarioError(where + ": YAML syntax error: " + e.msg, source, line, column, "");
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // empty file
  Loader loader(source, std::move(overrides));
  if (root.IsMap()) loader.ApplyOverrides(root);
  return loader.Load(root, DefaultName(source), base_dir);
}

}  // namespace mm::scenario::detail
