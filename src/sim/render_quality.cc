#include "mm/sim/render_quality.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace mm::sim {

const std::vector<std::string>& RenderQualityNames() {
  static const std::vector<std::string> names = {"draft", "standard", "high"};
  return names;
}

std::string RenderQualityName(RenderQuality quality) {
  return RenderQualityNames()[static_cast<std::size_t>(quality)];
}

RenderQuality ParseRenderQuality(const std::string& name) {
  const auto& names = RenderQualityNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<RenderQuality>(it - names.begin());
  std::string choices;
  for (const std::string& n : names) choices += (choices.empty() ? "" : ", ") + n;
  throw std::invalid_argument("quality '" + name + "' not known; available: [" + choices + "]");
}

RendererConfig RendererConfigFor(RenderQuality quality) {
  // In llvmpipe shadows (a second pass over every geom, and the shadow-map lookups) and 2x
  // multisampling each about double a frame's cost, and a 960x540 frame costs 1.3x a 640x480
  // one (sim_render_bench, docs/running-scenarios.md, Videos): for `standard` the size is the cheap way to make
  // the paths, the force arrow and the caption sharper, the other two are not, for a batch of
  // 27 000 frames on two cores. `high` keeps RendererConfig's shadow map (2048 texels).
  struct Look {
    int width, height, samples;
    bool shadows;
  };
  static constexpr Look kLooks[] = {
      {640, 480, 0, false},   // draft
      {960, 540, 0, false},   // standard
      {1280, 720, 4, true},   // high
  };
  const Look& look = kLooks[static_cast<int>(quality)];
  RendererConfig c;
  c.width = look.width;
  c.height = look.height;
  c.samples = look.samples;
  c.shadows = look.shadows;
  return c;
}

int ThreadsPerRender(int parallel, int cores) {
  return std::max(1, std::max(1, cores) / std::max(1, parallel));
}

std::string UseRendererThreads(int threads) {
  // 0 makes llvmpipe rasterise in the thread that renders: one thread a render, no hand-offs.
  const int lp = threads > 1 ? threads : 0;
  setenv("LP_NUM_THREADS", std::to_string(lp).c_str(), /*overwrite=*/0);
  const char* value = std::getenv("LP_NUM_THREADS");
  return value != nullptr ? value : "";
}

}  // namespace mm::sim
