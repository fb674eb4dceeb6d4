#include "scenario/schema/key_renames.h"

#include "scenario/schema/yaml_text.h"

namespace mm::scenario::detail {

const std::vector<KeyRename>& KeyRenames() {
  static const std::vector<KeyRename> renames = {
      // Each trajectory type's parameters in a sub-map of their own.
      {"task.trajectory.line_offset_m", "task.trajectory.line.offset_m", "0.1.0"},
      {"task.trajectory.line_segments", "task.trajectory.line.segments", "0.1.0"},
      {"task.trajectory.sine_length_m", "task.trajectory.sine.length_m", "0.1.0"},
      {"task.trajectory.sine_amplitude_m", "task.trajectory.sine.amplitude_m", "0.1.0"},
      {"task.trajectory.sine_cycles", "task.trajectory.sine.cycles", "0.1.0"},
      {"task.trajectory.figure8_radius_m", "task.trajectory.figure8.radius_m", "0.1.0"},
      {"task.trajectory.square_side_m", "task.trajectory.square.side_m", "0.1.0"},
      {"task.trajectory.ellipse_rx_m", "task.trajectory.ellipse.rx_m", "0.1.0"},
      {"task.trajectory.ellipse_ry_m", "task.trajectory.ellipse.ry_m", "0.1.0"},
      {"task.trajectory.spiral_length_m", "task.trajectory.spiral.length_m", "0.1.0"},
      {"task.trajectory.spiral_radius_m", "task.trajectory.spiral.radius_m", "0.1.0"},
      {"task.trajectory.spiral_turns", "task.trajectory.spiral.turns", "0.1.0"},
      {"task.trajectory.rotate_axis1", "task.trajectory.rotate.axis1", "0.1.0"},
      {"task.trajectory.rotate_angle1_rad", "task.trajectory.rotate.angle1_rad", "0.1.0"},
      {"task.trajectory.rotate_axis2", "task.trajectory.rotate.axis2", "0.1.0"},
      {"task.trajectory.rotate_angle2_rad", "task.trajectory.rotate.angle2_rad", "0.1.0"},
      // The dampers' approach speed with its unit in its name, as the distances have.
      {"controller.obstacles.xi", "controller.obstacles.xi_mps", "0.1.0"},
      {"controller.arm_avoidance.xi", "controller.arm_avoidance.xi_mps", "0.1.0"},
      {"controller.joint_limits.xi", "controller.joint_limits.xi_radps", "0.1.0"},
      // The last keys without their unit in their name.
      {"controller.push.v_push", "controller.push.speed_mps", "0.1.0"},
      {"controller.push.alpha_f", "controller.push.alpha_f_per_tick", "0.1.0"},
      {"controller.push.goal", "controller.push.goal_m", "0.1.0"},
      {"controller.bounds.arm", "controller.bounds.arm_radps", "0.1.0"},
      {"sim.arm_accel_limit", "sim.arm_accel_limit_radps2", "0.1.0"},
  };
  return renames;
}

std::string GenericPath(std::string_view path) {
  std::string out;
  out.reserve(path.size());
  bool in_index = false;
  for (const char c : path) {
    if (c == '[') {
      in_index = true;
      out += "[]";
    } else if (c == ']') {
      in_index = false;
    } else if (!in_index) {
      out += c;
    }
  }
  return out;
}

const KeyRename* FindKeyRename(std::string_view path) {
  const std::string generic = GenericPath(path);
  for (const KeyRename& r : KeyRenames()) {
    if (generic == r.old_path) return &r;
  }
  return nullptr;
}

std::string NewKeyBelowParent(const KeyRename& rename) {
  const std::string old_path = rename.old_path;
  const auto cut = old_path.find_last_of('.');
  const std::size_t parent = cut == std::string::npos ? 0 : cut + 1;  // with its '.'
  return std::string(rename.new_path).substr(parent);
}

std::string UnknownKeyMessage(const std::string& key, const std::string& path,
                              const std::vector<std::string_view>& valid) {
  const std::string where = path.empty() ? std::string("at the top level") : "in " + path;
  // Refused, not read under its new name: one spelling per key (in run folders, study tables
  // and --set), and the fix is one command.
  if (const KeyRename* r = FindKeyRename(ChildPath(path, key))) {
    return "key '" + key + "' " + where + " was renamed since " + r->since + "; did you mean '" +
           NewKeyBelowParent(*r) + "' (" + GenericPath(r->new_path) +
           ")? `mmsim upgrade FILE` rewrites a file to the new names";
  }
  std::string msg = "unknown key '" + key + "' " + where;
  const std::string hint = Suggest(key, valid);
  if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
  return msg + " [valid: " + Join(valid) + "]";
}

}  // namespace mm::scenario::detail
