// The cross-field rules of the scenario schema, each in this one place; scenario_fields.h
// attaches each to its section, and the reader reports a broken rule at the key it names.
#include <string>
#include <vector>

#include "scenario/schema/scenario_fields.h"

namespace mm::scenario::detail {

// The whole trajectory within the longest run: its length is sampled in counts too (the video's
// desired path, in 20 ms steps, as an int).
RuleError LapsWithinLongestRun(const control::TrajectoryConfig& t) {
  if (t.laps * t.duration_s <= kMaxDurationS) return {};
  return {"laps", "expected laps * duration_s <= " + FormatNumber(kMaxDurationS) +
                      " s (scenario limit: the whole trajectory within the longest run), found " +
                      std::to_string(t.laps) + " * " + FormatNumber(t.duration_s) + " s"};
}

RuleError ScheduleTimesIncrease(const std::vector<WrenchStep>& schedule) {
  for (std::size_t i = 1; i < schedule.size(); ++i) {
    if (schedule[i].t_s > schedule[i - 1].t_s) continue;
    return {"wrench_schedule[" + std::to_string(i) + "].t_s",
            "expected t_s > " + FormatNumber(schedule[i - 1].t_s) +
                " (steps in increasing time), found " + FormatNumber(schedule[i].t_s)};
  }
  return {};
}

}  // namespace mm::scenario::detail
