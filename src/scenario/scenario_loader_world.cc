#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "mm/sim/world.h"
#include "scenario_loader.h"
#include "scenario_loader_limits.h"

namespace mm::scenario::detail {

namespace fs = std::filesystem;

void Loader::LoadSim(const YAML::Node& n, const fs::path& base_dir, sim::WorldConfig* w) {
  CheckMap(n, "sim",
           {"model_path", "scene_xml", "timestep_s", "latency_ticks", "base_accel_limit",
            "arm_accel_limit", "servo_frequency_hz", "servo_damping_ratio", "ft_rate_hz"});
  ForEach(n, "sim", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "model_path") {
      std::string model = String(v, p);
      if (!model.empty()) {
        // Relative to the scenario file, so a scenario and its model can move together; the
        // written scenario.yaml then holds the absolute path and still works from the run dir.
        fs::path mp(model);
        if (mp.is_relative()) mp = fs::absolute(base_dir / mp).lexically_normal();
        std::error_code ec;
        if (!fs::is_regular_file(mp, ec)) {
          Fail(v, p,
               "expected an existing MJCF file, found " + Quote(model) +
                   (mp.string() != model ? " (" + mp.string() + ")" : ""));
        }
        model = mp.string();
      }
      w->model_path = model;
    }
    if (k == "scene_xml") w->scene_xml = String(v, p);
    if (k == "timestep_s") {
      const double ts = Number(v, p, kPositive, kTimestep);
      const double ratio = w->control_period_s / ts;
      const double substeps = std::round(ratio);
      if (substeps < 1.0 || std::abs(ratio - substeps) > 1e-9 * ratio) {
        Fail(v, p,
             "expected a physics step that divides the control period " +
                 FormatNumber(w->control_period_s) + " s (e.g. 0.001, 0.002, 0.004), found " +
                 v.Scalar());
      }
      w->timestep_s = ts;
      timestep_given_ = true;
    }
    if (k == "latency_ticks") {
      w->actuation.latency_ticks = static_cast<int>(Integer(v, p, 1, sim::World::kMaxLatencyTicks));
    }
    if (k == "base_accel_limit") w->actuation.base_accel_limit = Vector<3>(v, p, kPositive);
    if (k == "arm_accel_limit") w->actuation.arm_accel_limit = Number(v, p, kPositive);
    if (k == "servo_frequency_hz") {
      w->actuation.servo_frequency_hz = Number(v, p, kPositive, kServoFrequency);
      servo_frequency_given_ = true;
    }
    if (k == "servo_damping_ratio") w->actuation.servo_damping_ratio = Number(v, p, kPositive);
    if (k == "ft_rate_hz") w->ft_rate_hz = Number(v, p, kPositive, kSensorRate);
  });
}

std::string Loader::ServoBoundKey() const {
  const std::string timestep = "sim.timestep_s", servo = "sim.servo_frequency_hz";
  return servo_frequency_given_ && (SetByOverride(servo) || !timestep_given_) ? servo : timestep;
}

void Loader::LoadNoise(const YAML::Node& n, sim::NoiseConfig* noise) {
  CheckMap(n, "noise",
           {"enabled", "mocap_position_m", "mocap_yaw_rad", "ft_force_N", "ft_torque_Nm",
            "ft_bias_force_N", "ft_bias_torque_Nm"});
  ForEach(n, "noise", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "enabled") noise->enabled = Bool(v, p);
    if (k == "mocap_position_m") noise->mocap_position_m = Number(v, p, kNonNegative);
    if (k == "mocap_yaw_rad") noise->mocap_yaw_rad = Number(v, p, kNonNegative);
    if (k == "ft_force_N") noise->ft_force_N = Vector<3>(v, p, kNonNegative, true);
    if (k == "ft_torque_Nm") noise->ft_torque_Nm = Vector<3>(v, p, kNonNegative, true);
    if (k == "ft_bias_force_N") noise->ft_bias_force_N = Number(v, p, kNonNegative);
    if (k == "ft_bias_torque_Nm") noise->ft_bias_torque_Nm = Number(v, p, kNonNegative);
  });
}

void Loader::LoadEnvironment(const YAML::Node& n, sim::SceneConfig* e) {
  CheckMap(n, "environment", {"table", "barrel", "obstacles", "perturbation"});
  ForEach(
      n, "environment", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
        if (key == "table") {
          sim::TableConfig& t = e->table;
          CheckMap(v, path,
                   {"enabled", "center_m", "size_m", "height_m", "thickness_m", "friction"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
            if (k == "enabled") t.enabled = Bool(x, p);
            if (k == "center_m") t.center_m = Vector<2>(x, p, kAny);
            if (k == "size_m") t.size_m = Vector<2>(x, p, kPositive);
            if (k == "height_m") t.height_m = Number(x, p, kPositive);
            if (k == "thickness_m") t.thickness_m = Number(x, p, kPositive);
            if (k == "friction") t.friction = Number(x, p, kNonNegative);
          });
          if (!(t.height_m > t.thickness_m)) {
            const std::string p = ChildPath(path, "height_m");
            FailAt(KeyMark(p), p,
                   "expected height_m > thickness_m = " + FormatNumber(t.thickness_m) + ", found " +
                       FormatNumber(t.height_m));
          }
        } else if (key == "barrel") {
          sim::BarrelConfig& b = e->barrel;
          CheckMap(v, path,
                   {"enabled", "position_m", "radius_m", "height_m", "mass_kg", "friction",
                    "contact_friction"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
            if (k == "enabled") b.enabled = Bool(x, p);
            if (k == "position_m") b.position_m = Vector<2>(x, p, kAny);
            if (k == "radius_m") b.radius_m = Number(x, p, kPositive);
            if (k == "height_m") b.height_m = Number(x, p, kPositive);
            if (k == "mass_kg") b.mass_kg = Number(x, p, kPositive);
            if (k == "friction") b.friction = Number(x, p, kNonNegative);
            if (k == "contact_friction") b.contact_friction = Number(x, p, kNonNegative);
          });
        } else if (key == "obstacles") {
          if (!v.IsSequence()) {
            Expected(v, path, "a list of {position_m: [x, y], radius_m: r, height_m: h} posts");
          }
          CheckListLength(v, path, kMaxListItems, "posts", kListWhy);
          e->obstacles.clear();
          for (std::size_t i = 0; i < v.size(); ++i) {
            const std::string ip = IndexPath(path, static_cast<int>(i));
            RecordMark(ip, v[i].Mark());
            sim::ObstacleConfig o;
            CheckMap(v[i], ip, {"position_m", "radius_m", "height_m"});
            ForEach(v[i], ip, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
              if (k == "position_m") o.position_m = Vector<2>(x, p, kAny);
              if (k == "radius_m") o.radius_m = Number(x, p, kPositive);
              if (k == "height_m") o.height_m = Number(x, p, kPositive);
            });
            e->obstacles.push_back(o);
          }
        } else if (key == "perturbation") {
          sim::PerturbationConfig& q = e->perturbation;
          CheckMap(v, path, {"enabled", "time_s", "duration_s", "force_N"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& x, const std::string& p) {
            if (k == "enabled") q.enabled = Bool(x, p);
            if (k == "time_s") q.time_s = Number(x, p, kNonNegative);
            if (k == "duration_s") q.duration_s = Number(x, p, kPositive);
            if (k == "force_N") q.force_N = Vector<3>(x, p, kAny);
          });
        }
      });
  if (e->perturbation.enabled && !e->barrel.enabled) {
    const std::string p = "environment.perturbation.enabled";
    FailAt(KeyMark(p), p,
           "expected a barrel to perturb (environment.barrel.enabled: true), found no barrel");
  }
}

void Loader::LoadHuman(const YAML::Node& n, sim::HumanConfig* h) {
  CheckMap(n, "human",
           {"enabled", "stiffness_N_per_m", "damping_Ns_per_m", "max_force_N", "path_m",
            "speed_mps", "start_time_s", "noise_N", "noise_time_constant_s"});
  ForEach(n, "human", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "enabled") h->enabled = Bool(v, p);
    if (k == "stiffness_N_per_m") h->stiffness_N_per_m = Number(v, p, kNonNegative);
    if (k == "damping_Ns_per_m") h->damping_Ns_per_m = Number(v, p, kNonNegative);
    if (k == "max_force_N") h->max_force_N = Number(v, p, kPositive);
    if (k == "speed_mps") h->speed_mps = Number(v, p, kPositive);
    if (k == "start_time_s") h->start_time_s = Number(v, p, kNonNegative);
    if (k == "noise_N") h->noise_N = Number(v, p, kNonNegative);
    if (k == "noise_time_constant_s") h->noise_time_constant_s = Number(v, p, kPositive);
    if (k == "path_m") {
      if (!v.IsSequence()) Expected(v, p, "a list of [x, y, z] offsets (m)");
      CheckListLength(v, p, kMaxListItems, "points", kListWhy);
      h->path_m.clear();
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string ip = IndexPath(p, static_cast<int>(i));
        RecordMark(ip, v[i].Mark());
        h->path_m.push_back(Vector<3>(v[i], ip, kAny));
      }
    }
  });
}

void Loader::LoadLidar(const YAML::Node& n, LidarSettings* l) {
  CheckMap(n, "lidar",
           {"enabled", "noise", "rate_hz", "noise_std_m", "range_max_m", "method", "max_distance_m",
            "gap_m", "max_object_size_m", "num_buckets", "bucket_radius_m", "capacity", "memory_s",
            "inflation_m"});
  ForEach(n, "lidar", [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "enabled") {
      l->enabled = Bool(v, p);
      lidar_enabled_given_ = true;
    }
    if (k == "noise") {
      l->noise = Bool(v, p);
      lidar_noise_given_ = true;
    }
    if (k == "rate_hz") l->sensor.rate_hz = Number(v, p, kPositive, kSensorRate);
    if (k == "noise_std_m") l->sensor.noise_std_m = Number(v, p, kNonNegative);
    if (k == "range_max_m") {
      l->sensor.range_max_m = Number(v, p, kPositive);
      if (!(l->sensor.range_max_m > l->sensor.range_min_m)) {
        Expected(v, p, "a range > range_min_m = " + FormatNumber(l->sensor.range_min_m));
      }
    }
    if (k == "method") {
      l->extraction.method = Enum(v, p, "an extraction method",
                                  std::vector<std::pair<std::string, control::ExtractionMethod>>{
                                      {"buckets", control::ExtractionMethod::kBuckets},
                                      {"clusters", control::ExtractionMethod::kClusters}});
    }
    if (k == "max_distance_m") {
      const double d = Number(v, p, kPositive);
      l->extraction.clusters.max_distance_m = d;
      l->extraction.buckets.max_distance_m = d;
    }
    if (k == "gap_m") l->extraction.clusters.gap_m = Number(v, p, kPositive);
    if (k == "max_object_size_m") {
      l->extraction.clusters.max_object_size_m = Number(v, p, kPositive);
    }
    if (k == "num_buckets") {
      l->extraction.buckets.num_buckets = static_cast<int>(Integer(v, p, 1, 1081));
    }
    if (k == "bucket_radius_m") {
      l->extraction.buckets.obstacle_radius_m = Number(v, p, kNonNegative);
    }
    if (k == "capacity") l->capacity = static_cast<int>(Integer(v, p, 1, 256));
    if (k == "memory_s") l->memory_s = Number(v, p, kNonNegative);
    if (k == "inflation_m") l->inflation_m = Number(v, p, kNonNegative);
  });
}

}  // namespace mm::scenario::detail
