// The time bar along the bottom of the window: how far the run (or a replay) is through its
// duration; in a replay a click on it seeks. Drawn into the picture's pixels, after the
// renderer, so that a live run and its replay show the same bar at the same time.
#pragma once

#include <cstdint>

namespace mm::view {

constexpr int kTimeBarPx = 8;  // its height

/// Paints the bar for `fraction` (0..1) of the way into an RGB picture (rows top-down).
void DrawTimeBar(double fraction, int width, int height, std::uint8_t* rgb);
/// Whether a click at window row y (from the top) is on the bar.
inline bool OnTimeBar(double y, int height) { return y >= height - 2 * kTimeBarPx && y < height; }

}  // namespace mm::view
