#include "view/time_bar.h"

#include <algorithm>
#include <cmath>

namespace mm::view {

void DrawTimeBar(double fraction, int width, int height, std::uint8_t* rgb) {
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
  for (int y = std::max(0, height - kTimeBarPx); y < height; ++y) {
    std::uint8_t* row = rgb + static_cast<std::size_t>(y) * width * 3;
    for (int x = 0; x < width; ++x) {
      const bool done = x < filled;
      row[3 * x] = done ? 70 : 30;
      row[3 * x + 1] = done ? 150 : 30;
      row[3 * x + 2] = done ? 230 : 30;
    }
  }
}

}  // namespace mm::view
