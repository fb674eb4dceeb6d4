// The overlays the viewer draws over the scene, each switched on and off by a key (and by a
// script's `overlay NAME`), listed in the F1 panel from this one table.
#pragma once

#include <array>
#include <string>

namespace mm::view {

enum class Layer {
  kPaths,           ///< desired (orange) and actual (blue) EE path, the base's trail
  kLidar,           ///< the latest scan's returns (red)
  kMemory,          ///< the obstacle circles the controller used, their tracked velocities
  kFootprint,       ///< the base's footprint (white) with its d_s (yellow) and d_i (violet) rings
  kDampers,         ///< a line (lime) from the footprint to each obstacle with a damper row
  kForces,          ///< measured (magenta) and desired (orange-red) force arrows
  kManipulability,  ///< a bar (teal) above the EE, m(q) relative to its value at the start
};
constexpr int kNumLayers = 7;

struct LayerInfo {
  Layer layer;
  const char* name;  ///< for scripts: `overlay NAME`
  char key;          ///< the key that toggles it
  const char* what;  ///< for the help panel
  bool on_at_start;
};

const std::array<LayerInfo, kNumLayers>& AllLayers();
const LayerInfo& Info(Layer layer);
/// Throws std::invalid_argument "overlay 'x' not known; available: [...]".
Layer LayerNamed(const std::string& name);
/// The layer on `key` (a typed character), or false.
bool LayerOnKey(unsigned int key, Layer* layer);

class LayerSet {
 public:
  LayerSet();
  bool on(Layer layer) const { return on_[static_cast<int>(layer)]; }
  void Toggle(Layer layer) { on_[static_cast<int>(layer)] = !on_[static_cast<int>(layer)]; }
  void Set(Layer layer, bool on) { on_[static_cast<int>(layer)] = on; }

 private:
  std::array<bool, kNumLayers> on_{};
};

}  // namespace mm::view
