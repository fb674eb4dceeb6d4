// The one interface of run metrics: each accumulator reads the per-tick record, may look at the
// state after the last step, and writes its named values. The runner holds a list of them,
// chosen by what the scenario contains, and concatenates what they write into metrics.csv.
#pragma once

#include "mm/scenario/metrics/named_metrics.h"
#include "mm/scenario/experiment/tick_record.h"

namespace mm::scenario {

class MetricAccumulator {
 public:
  virtual ~MetricAccumulator() = default;

  /// One tick. Never allocates (the 125 Hz loop allocates nothing after start-up).
  virtual void Add(const TickRecord& tick) = 0;

  /// The state after the last step; called once, after the last Add. Most metrics ignore it.
  virtual void End(const EndRecord& /*end*/) {}

  /// Appends the named values in the order of metrics.csv's columns.
  virtual void Write(Metrics* out) const = 0;

  /// Write into a fresh row (for tests and single use).
  Metrics Finish() const {
    Metrics m;
    Write(&m);
    return m;
  }
};

}  // namespace mm::scenario
