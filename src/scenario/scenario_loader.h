// The scenario schema (internal to mm::scenario): Loader reads each section of a scenario file
// into the typed configs of scenario.h, on YamlReader's strict reads and messages.
// scenario_loader.cc holds the top level, the robot and the outputs; scenario_loader_controller.cc
// the controller and the task; scenario_loader_world.cc the sim, noise, environment, human and
// lidar.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mm/scenario/scenario.h"
#include "scenario_overrides.h"
#include "yaml_reader.h"

namespace mm::scenario::detail {

// One scenario: ApplyOverrides on the parsed file, then Load.
class Loader : private YamlReader {
 public:
  Loader(std::string source, std::vector<Override> overrides)
      : YamlReader(std::move(source), std::move(overrides)) {}

  using YamlReader::ApplyOverrides;

  // Reads and validates `root`; `default_name` is used when the file gives no name, and a
  // relative sim.model_path is resolved against `base_dir`.
  Scenario Load(const YAML::Node& root, const std::string& default_name,
                const std::filesystem::path& base_dir);

 private:
  // ---- Sections ----

  void LoadRobot(const YAML::Node& n, RobotStart* robot);
  void CheckArm(const Scenario& s);
  void LoadController(const YAML::Node& n, control::ControllerConfig* c);
  void LoadTask(const YAML::Node& n, TaskSettings* t);
  void LoadTrajectory(const YAML::Node& n, const std::string& path, control::TrajectoryConfig* t);
  void LoadSim(const YAML::Node& n, const std::filesystem::path& base_dir, sim::WorldConfig* w);
  void LoadNoise(const YAML::Node& n, sim::NoiseConfig* noise);
  void LoadOutputs(const YAML::Node& n, OutputSettings* o);
  void LoadEnvironment(const YAML::Node& n, sim::SceneConfig* e);
  void LoadHuman(const YAML::Node& n, sim::HumanConfig* h);
  void LoadLidar(const YAML::Node& n, LidarSettings* l);
  void LoadWrenchSchedule(const YAML::Node& n, const std::string& path,
                          std::vector<WrenchStep>* schedule);

  // Whether the file set lidar.enabled / lidar.noise: if not, Load derives them from the
  // environment's obstacles and the world's noise switch.
  bool lidar_enabled_given_ = false, lidar_noise_given_ = false;
  // Whether the file or an override set sim.timestep_s / sim.servo_frequency_hz: the servo's
  // omega h bound (a cross-field check) is reported at the key the user changed.
  bool timestep_given_ = false, servo_frequency_given_ = false;
  std::string ServoBoundKey() const;
};

// Parses `yaml` (from `source`, which names it in messages) and `override_texts`, applies the
// overrides and loads the result. Throws ScenarioError.
Scenario LoadFromText(const std::string& yaml, const std::string& source,
                      const std::vector<std::string>& override_texts,
                      const std::filesystem::path& base_dir);

}  // namespace mm::scenario::detail
