// The viewer's live plots (MuJoCo's mjvFigure, key `g`): the EE position error, the measured
// and desired force, and the base's and the arm's clearance, over the last kWindowS seconds,
// down the right-hand side of the window.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <vector>

#include "mm/sim/renderer.h"

namespace mm::view {

struct PlotSample {
  double t_s = 0.0;
  double ee_error_mm = 0.0;
  double force_N = 0.0;
  double desired_force_N = 0.0;
  double base_clearance_m = 0.0;  ///< nearest obstacle to the footprint (+inf: none)
  double arm_clearance_m = 0.0;   ///< nearest the arm's dampers saw (+inf: none)
};

class Plots {
 public:
  static constexpr double kWindowS = 10.0;
  static constexpr int kCapacity = 1250;  // kWindowS at 125 Hz

  Plots();
  ~Plots();
  /// Forgets the samples (a restart, a reload, a seek).
  void Clear();
  /// One tick's values. Allocates nothing: a fixed ring of kCapacity samples.
  void Record(const PlotSample& sample);
  /// Fills the figures with the window's samples and adds them to `overlay`, in a column at
  /// the right of a width x height picture.
  void AddTo(int width, int height, sim::SceneOverlay* overlay);
  int size() const { return size_; }

 private:
  void FillLine(int figure, int line, double PlotSample::*value, double scale);

  std::vector<PlotSample> ring_;
  int head_ = 0, size_ = 0;
  std::array<std::unique_ptr<mjvFigure>, 3> figures_;
};

}  // namespace mm::view
