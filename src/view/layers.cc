#include "view/layers.h"

#include <stdexcept>

namespace mm::view {

const std::array<LayerInfo, kNumLayers>& AllLayers() {
  static const std::array<LayerInfo, kNumLayers> layers = {{
      {Layer::kPaths, "paths", '1', "EE paths, base trail", true},
      {Layer::kLidar, "lidar", '2', "lidar returns", true},
      {Layer::kMemory, "memory", '3', "obstacle memory, velocities", true},
      {Layer::kFootprint, "footprint", '4', "footprint, d_s and d_i rings", false},
      {Layer::kDampers, "dampers", '5', "active damper rows", false},
      {Layer::kForces, "forces", '6', "measured / desired force", true},
      {Layer::kManipulability, "manipulability", '7', "manipulability bar", false},
  }};
  return layers;
}

const LayerInfo& Info(Layer layer) { return AllLayers()[static_cast<int>(layer)]; }

Layer LayerNamed(const std::string& name) {
  std::string names;
  for (const LayerInfo& info : AllLayers()) {
    if (name == info.name) return info.layer;
    names += (names.empty() ? "" : ", ") + std::string(info.name);
  }
  throw std::invalid_argument("overlay '" + name + "' not known; available: [" + names + "]");
}

bool LayerOnKey(unsigned int key, Layer* layer) {
  for (const LayerInfo& info : AllLayers()) {
    if (key == static_cast<unsigned char>(info.key)) {
      *layer = info.layer;
      return true;
    }
  }
  return false;
}

LayerSet::LayerSet() {
  for (const LayerInfo& info : AllLayers()) on_[static_cast<int>(info.layer)] = info.on_at_start;
}

}  // namespace mm::view
