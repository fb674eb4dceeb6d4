// Ground-truth contacts and arm clearance over a run, accumulated from what the world's
// sim::ContactProbe reported each tick (TickRecord::obstacle_contacts, arm_clearance_m).
#pragma once

#include <limits>

#include "mm/scenario/metrics/metric_accumulator.h"

namespace mm::scenario {

/// contacts_with_obstacles: distinct contacts, i.e. ticks at which a robot-obstacle contact
/// begins (a touch that lasts is one contact); obstacle_contact_ticks: ticks with any; and,
/// with posts, min_arm_clearance_m.
class ContactMetrics : public MetricAccumulator {
 public:
  explicit ContactMetrics(bool has_posts) : has_posts_(has_posts) {}
  void Add(const TickRecord& tick) override;
  void Write(Metrics* out) const override;

 private:
  bool has_posts_;
  bool touching_ = false;
  long contacts_ = 0, contact_ticks_ = 0;
  double min_arm_clearance_ = std::numeric_limits<double>::infinity();
};

}  // namespace mm::scenario
