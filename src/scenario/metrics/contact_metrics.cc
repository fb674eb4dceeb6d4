#include "mm/scenario/metrics/contact_metrics.h"

#include <algorithm>

namespace mm::scenario {

void ContactMetrics::Add(const TickRecord& tick) {
  const bool touching = tick.obstacle_contacts > 0;
  contacts_ += touching && !touching_;
  contact_ticks_ += touching;
  touching_ = touching;
  min_arm_clearance_ = std::min(min_arm_clearance_, tick.arm_clearance_m);
}

void ContactMetrics::Write(Metrics* out) const {
  out->emplace_back("contacts_with_obstacles", static_cast<double>(contacts_));
  out->emplace_back("obstacle_contact_ticks", static_cast<double>(contact_ticks_));
  if (has_posts_) out->emplace_back("min_arm_clearance_m", min_arm_clearance_);
}

}  // namespace mm::scenario
