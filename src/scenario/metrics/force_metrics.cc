#include "mm/scenario/metrics/force_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace mm::scenario {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The true force counts as contact above this (N): the start of the RMS window, so that the
// approach to the table before the first touch is not an "error".
constexpr double kContactForceN = 0.5;

double Rms(double sum_sq, long n) { return n > 0 ? std::sqrt(sum_sq / n) : kNaN; }

}  // namespace

ForceStepMetrics::ForceStepMetrics(std::vector<double> step_start_s,
                                   std::vector<double> step_force_N, double end_s,
                                   double steady_window_s, double band_N)
    : start_(std::move(step_start_s)),
      force_(std::move(step_force_N)),
      end_s_(end_s),
      window_s_(steady_window_s),
      band_N_(band_N) {
  if (start_.empty() || start_.size() != force_.size()) {
    throw std::invalid_argument("ForceStepMetrics: expected as many step forces as start times");
  }
  for (std::size_t i = 1; i < start_.size(); ++i) {
    if (!(start_[i] > start_[i - 1])) {
      throw std::invalid_argument("ForceStepMetrics: step starts must increase");
    }
  }
  steps_.resize(start_.size());
}

int ForceStepMetrics::StepAt(double t) const {
  int i = -1;
  for (std::size_t k = 0; k < start_.size() && start_[k] <= t + 1e-9; ++k) i = static_cast<int>(k);
  return i;
}

void ForceStepMetrics::Add(const TickRecord& tick) {
  const double t = tick.t, f_desired = tick.f_desired_N;
  const double f_measured = tick.f_measured_N, f_true = tick.f_table_N;
  if (!contact_ && f_true > kContactForceN) contact_ = true;
  if (contact_) {
    sum_sq_meas_ += (f_measured - f_desired) * (f_measured - f_desired);
    sum_sq_true_ += (f_true - f_desired) * (f_true - f_desired);
    ++n_rms_;
  }
  const int i = StepAt(t);
  if (i < 0) return;
  Step& s = steps_[i];
  const double step_end = i + 1 < num_steps() ? start_[i + 1] : end_s_;
  if (t >= step_end - window_s_ - 1e-9) {
    s.sum_meas += f_measured;
    s.sum_true += f_true;
    ++s.n_window;
  }
  // Entered the band at the first tick inside after the last tick outside.
  if (std::abs(f_true - force_[i]) > band_N_) {
    s.inside_since_t = -1.0;
  } else if (s.inside_since_t < 0.0) {
    s.inside_since_t = t;
  }
  const double previous = i > 0 ? force_[i - 1] : 0.0;
  const double direction = force_[i] >= previous ? 1.0 : -1.0;
  s.overshoot = std::max(s.overshoot, direction * (f_true - force_[i]));
}

void ForceStepMetrics::Write(Metrics* out) const {
  double max_abs = 0.0;
  for (int i = 0; i < num_steps(); ++i) {
    const Step& s = steps_[i];
    const std::string p = "step" + std::to_string(i) + "_";
    const double ss = s.n_window > 0 ? s.sum_meas / s.n_window - force_[i] : kNaN;
    const double ss_true = s.n_window > 0 ? s.sum_true / s.n_window - force_[i] : kNaN;
    const double settle = s.inside_since_t >= 0.0 ? s.inside_since_t - start_[i] : kNaN;
    out->emplace_back(p + "fd_N", force_[i]);
    out->emplace_back(p + "ss_err_N", ss);
    out->emplace_back(p + "ss_err_true_N", ss_true);
    out->emplace_back(p + "settle_s", settle);
    out->emplace_back(p + "overshoot_N", s.overshoot);
    max_abs = std::isnan(ss) || std::isnan(max_abs) ? kNaN : std::max(max_abs, std::abs(ss));
  }
  out->emplace_back("max_abs_ss_err_N", max_abs);
  out->emplace_back("rms_force_err_N", Rms(sum_sq_meas_, n_rms_));
  out->emplace_back("rms_force_err_true_N", Rms(sum_sq_true_, n_rms_));
}

SurfaceMetrics::SurfaceMetrics(double lap_s, int laps, std::vector<Eigen::Vector2d> desired_path_xy)
    : lap_s_(lap_s), path_(std::move(desired_path_xy)) {
  if (!(lap_s_ > 0.0) || laps < 1 || path_.size() < 2) {
    throw std::invalid_argument("SurfaceMetrics: expected lap_s > 0, laps >= 1, >= 2 path points");
  }
  laps_.resize(laps);
}

double SurfaceMetrics::PathDistance(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = path_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = path_[i];
    const Eigen::Vector2d& b = path_[(i + 1) % n];
    const Eigen::Vector2d ab = b - a;
    const double len_sq = ab.squaredNorm();
    const double u = len_sq > 0.0 ? std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + u * ab - p).squaredNorm());
  }
  return std::sqrt(best);
}

void SurfaceMetrics::Add(const TickRecord& tick) {
  const double t = tick.t, f_desired = tick.f_desired_N;
  const double f_measured = tick.f_measured_N, f_true = tick.f_table_N;
  const Eigen::Vector2d p_xy = tick.ee.p.head<2>(), p_des_xy = tick.ee_desired.p.head<2>();
  const long k = static_cast<long>(std::floor(t / lap_s_ + 1e-9));
  if (k < 0 || k >= static_cast<long>(laps_.size())) return;
  Lap& lap = laps_[k];
  lap.sum_fd += f_desired;
  lap.sq_meas += (f_measured - f_desired) * (f_measured - f_desired);
  lap.sq_true += (f_true - f_desired) * (f_true - f_desired);
  const double d = PathDistance(p_xy);
  lap.sq_path += d * d;
  lap.sq_track += (p_xy - p_des_xy).squaredNorm();
  ++lap.n;
}

void SurfaceMetrics::Write(Metrics* out) const {
  double max_force = 0.0, max_path = 0.0;
  for (std::size_t i = 0; i < laps_.size(); ++i) {
    const Lap& l = laps_[i];
    const std::string p = "lap" + std::to_string(i) + "_";
    const double rf = Rms(l.sq_meas, l.n), rp = 1e3 * Rms(l.sq_path, l.n);
    out->emplace_back(p + "fd_N", l.n > 0 ? l.sum_fd / l.n : kNaN);
    out->emplace_back(p + "rms_force_err_N", rf);
    out->emplace_back(p + "rms_force_err_true_N", Rms(l.sq_true, l.n));
    out->emplace_back(p + "rms_path_err_mm", rp);
    out->emplace_back(p + "rms_xy_track_err_mm", 1e3 * Rms(l.sq_track, l.n));
    max_force = std::isnan(rf) ? kNaN : std::max(max_force, rf);
    max_path = std::isnan(rp) ? kNaN : std::max(max_path, rp);
  }
  out->emplace_back("max_lap_rms_force_err_N", max_force);
  out->emplace_back("max_lap_rms_path_err_mm", max_path);
}

}  // namespace mm::scenario
