#include "mm/scenario/metrics/fault_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mm::scenario {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSlackS = 1e-9;     // tick times k dt against fault times
constexpr double kRestSpeed = 1e-3;  // m/s or rad/s: every joint slower is at rest

bool Stopping(const control::ControllerOutput& out) {
  return out.input_faults != 0 || out.fallback == control::Fallback::kSafeStop ||
         out.fallback == control::Fallback::kBackAway;
}

// |u| / bound; a zero bound is only met by a zero command.
double Ratio(double u, double bound) {
  if (bound > 0.0) return std::abs(u) / bound;
  return u == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
}

}  // namespace

FaultMetrics::FaultMetrics(const std::vector<FaultSpec>& faults,
                           const control::VelocityBounds& bounds)
    : bound_hi_(bounds.u_max.cwiseAbs()),
      bound_lo_(bounds.u_min.cwiseAbs()),
      detect_s_(kNaN),
      safe_s_(kNaN),
      resume_s_(kNaN) {
  if (faults.empty()) throw std::invalid_argument("FaultMetrics: expected at least one fault");
  // The faults in any order: t0 the earliest start, t1 the latest end.
  t0_ = faults.front().t_s;
  t1_ = faults.front().t_end_s();
  t_settled_ = t1_;
  for (const FaultSpec& f : faults) {
    t0_ = std::min(t0_, f.t_s);
    t1_ = std::max(t1_, f.t_end_s());
    t_settled_ = std::max(t_settled_, f.t_end_s() + f.recovery_s);
  }
}

void FaultMetrics::Add(const TickRecord& tick) {
  const double t = tick.t;
  const control::ControllerOutput& out = *tick.output;
  const bool stopping = Stopping(out);
  if (std::isnan(detect_s_) && t >= t0_ - kSlackS && stopping) detect_s_ = t - t0_;
  if (std::isnan(resume_s_) && t >= t1_ - kSlackS && !stopping) resume_s_ = t - t1_;
  if (std::isnan(safe_s_) && has_previous_ && t > t0_ + kSlackS && t > t_previous_) {
    const double speed = ((tick.q - q_previous_) / (t - t_previous_)).cwiseAbs().maxCoeff();
    if (speed < kRestSpeed) safe_s_ = t - t0_;
  }
  has_previous_ = true;
  t_previous_ = t;
  q_previous_ = tick.q;

  // The worst force while the fault can act: from its start to the end of its recovery (an
  // impact before it, e.g. the barrel's at 0.5 s, is the fault-free run's).
  if (t >= t0_ - kSlackS && t < t_settled_ - kSlackS) {
    max_force_N_ = std::max({max_force_N_, tick.f_table_N, tick.f_barrel_N});
  }
  if (!out.u.allFinite()) ++nan_ticks_;
  for (int i = 0; i < out.u.size(); ++i) {
    const double u = out.u[i];
    if (!std::isfinite(u)) continue;
    max_ratio_ = std::max(max_ratio_, Ratio(u, u >= 0.0 ? bound_hi_[i] : bound_lo_[i]));
  }
  if (t >= t_settled_ - kSlackS) {
    const double err_mm = 1e3 * tick.pos_err_m;
    sum_sq_mm_ += err_mm * err_mm;
    ++n_post_;
  }
}

void FaultMetrics::Write(Metrics* out) const {
  out->emplace_back("fault_detect_s", detect_s_);
  out->emplace_back("fault_safe_s", safe_s_);
  out->emplace_back("fault_resume_s", resume_s_);
  out->emplace_back("fault_max_force_N", max_force_N_);
  out->emplace_back("fault_max_command_ratio", max_ratio_);
  out->emplace_back("fault_nan_ticks", static_cast<double>(nan_ticks_));
  out->emplace_back("post_fault_pos_rms_mm", n_post_ > 0 ? std::sqrt(sum_sq_mm_ / n_post_) : kNaN);
}

}  // namespace mm::scenario
