#include "mm/scenario/metrics/controller_health.h"

namespace mm::scenario {
namespace {

using control::Fallback;

std::size_t Index(Fallback f) { return static_cast<std::size_t>(f); }

}  // namespace

void ControllerHealth::Add(const control::ControllerOutput& out) {
  const std::size_t kind = Index(out.fallback);
  if (kind < kKinds) ++by_fallback_[kind];
  fallbacks_ += out.fallback != Fallback::kNone;
  // The controller commands zero when QP1 gives nothing usable, and also when it had no finite
  // q to pose QP1 with: only the first is the solver's failure.
  if (out.fallback == Fallback::kZeroCommand) {
    if (out.qp1_solved) {
      ++qp_failures_;
    } else {
      ++non_finite_q_;
    }
  }
}

long ControllerHealth::Count(Fallback f) const {
  const std::size_t kind = Index(f);
  return kind < kKinds ? by_fallback_[kind] : 0;
}

void ControllerHealth::Write(Metrics* out) const {
  const auto count = [](long n) { return static_cast<double>(n); };
  out->insert(out->end(),
              {
                  {"qp_failures", count(qp_failures_)},
                  {"fallback_ticks", count(fallbacks_)},
                  {"relaxed_obstacle_rows_ticks", count(Count(Fallback::kRelaxedObstacleRows))},
                  {"stop_toward_obstacles_ticks", count(Count(Fallback::kStopTowardObstacles))},
                  {"watchdog_stop_ticks", count(Count(Fallback::kSafeStop))},
                  {"back_away_ticks", count(Count(Fallback::kBackAway))},
                  {"non_finite_q_ticks", count(non_finite_q_)},
              });
}

std::string_view ControllerHealth::Status() const {
  if (qp_failures_ > 0) return "qp_failures";
  if (non_finite_q_ > 0) return "non_finite_q";
  if (Count(Fallback::kSafeStop) > 0) return "watchdog_stop";
  if (Count(Fallback::kBackAway) > 0) return "back_away";
  if (Count(Fallback::kRelaxedObstacleRows) + Count(Fallback::kStopTowardObstacles) > 0) {
    return "obstacle_fallback";
  }
  return "ok";
}

}  // namespace mm::scenario
