#include "view/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace mm::view {
namespace {

struct LineStyle {
  const char* name;
  float rgb[3];
};

void Style(mjvFigure* f, const char* title, const char* ylabel_format) {
  mjv_defaultFigure(f);
  std::snprintf(f->title, sizeof f->title, "%s", title);
  std::snprintf(f->xlabel, sizeof f->xlabel, "t (s)");
  std::snprintf(f->yformat, sizeof f->yformat, "%s", ylabel_format);
  std::snprintf(f->xformat, sizeof f->xformat, "%%.0f");
  f->flg_legend = 1;
  f->flg_extend = 1;
  f->gridsize[0] = 3;
  f->gridsize[1] = 3;
  f->figurergba[3] = 0.6f;  // the scene shows through
  f->range[1][0] = 0.0f;    // y from 0, up to what the data need
  f->range[1][1] = 0.0f;
}

void Line(mjvFigure* f, int line, const LineStyle& style) {
  std::snprintf(f->linename[line], sizeof f->linename[line], "%s", style.name);
  std::memcpy(f->linergb[line], style.rgb, sizeof style.rgb);
}

}  // namespace

Plots::Plots() : ring_(kCapacity) {
  for (auto& f : figures_) f = std::make_unique<mjvFigure>();
  Style(figures_[0].get(), "EE position error (mm)", "%.1f");
  Line(figures_[0].get(), 0, {"error", {0.15f, 0.45f, 0.95f}});
  Style(figures_[1].get(), "force (N)", "%.0f");
  Line(figures_[1].get(), 0, {"measured", {0.9f, 0.1f, 0.8f}});
  Line(figures_[1].get(), 1, {"desired", {1.0f, 0.35f, 0.0f}});
  Style(figures_[2].get(), "clearance (m)", "%.2f");
  Line(figures_[2].get(), 0, {"base", {1.0f, 0.9f, 0.0f}});
  Line(figures_[2].get(), 1, {"arm", {0.0f, 0.85f, 0.95f}});
}

Plots::~Plots() = default;

void Plots::Clear() {
  head_ = 0;
  size_ = 0;
}

void Plots::Record(const PlotSample& sample) {
  ring_[static_cast<std::size_t>(head_)] = sample;
  head_ = (head_ + 1) % kCapacity;
  size_ = std::min(size_ + 1, kCapacity);
}

// The window's samples, oldest first, thinned to what a figure holds; a value that is not
// finite (no obstacle in range) is left out.
void Plots::FillLine(int figure, int line, double PlotSample::*value, double scale) {
  mjvFigure* f = figures_[static_cast<std::size_t>(figure)].get();
  const int stride = std::max(1, (size_ + mjMAXLINEPNT - 1) / mjMAXLINEPNT);
  int n = 0;
  for (int i = 0; i < size_ && n < mjMAXLINEPNT; i += stride) {
    const PlotSample& s = ring_[static_cast<std::size_t>((head_ - size_ + i + kCapacity) % kCapacity)];
    const double v = s.*value;
    if (!std::isfinite(v)) continue;
    f->linedata[line][2 * n] = static_cast<float>(s.t_s);
    f->linedata[line][2 * n + 1] = static_cast<float>(scale * v);
    ++n;
  }
  f->linepnt[line] = n;
}

void Plots::AddTo(int width, int height, sim::SceneOverlay* overlay) {
  FillLine(0, 0, &PlotSample::ee_error_mm, 1.0);
  FillLine(1, 0, &PlotSample::force_N, 1.0);
  FillLine(1, 1, &PlotSample::desired_force_N, 1.0);
  FillLine(2, 0, &PlotSample::base_clearance_m, 1.0);
  FillLine(2, 1, &PlotSample::arm_clearance_m, 1.0);
  const int w = width / 4, h = height / 4;  // three of them: the left 3/4 stays clear
  for (int i = 0; i < 3; ++i) {
    mjvFigure* f = figures_[static_cast<std::size_t>(i)].get();
    // The x axis spans the window, so that the plot scrolls rather than squeezes.
    if (size_ > 0) {
      const PlotSample& last = ring_[static_cast<std::size_t>((head_ - 1 + kCapacity) % kCapacity)];
      f->range[0][1] = static_cast<float>(std::max(last.t_s, kWindowS));
      f->range[0][0] = f->range[0][1] - static_cast<float>(kWindowS);
    }
    overlay->figures.push_back({f, width - w, height - (i + 1) * h, w, h});
  }
}

}  // namespace mm::view
