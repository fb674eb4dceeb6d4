// The scenario limits (internal to mm::scenario): bounds on the values that become a count, a
// period, an index or an allocation on the way from a scenario file to a run, far beyond any
// experiment. Each is checked once, at the key that scenario_fields.h declares with it; the sim's
// own limits (timestep, sensor rates, servo) come from mm/sim/config.h so that the loader and
// ValidateWorldConfig agree. The generated docs/scenario-reference.md lists them for users,
// each with its `why`.
#pragma once

#include <cstddef>
#include <limits>

#include "mm/sim/config.h"
#include "scenario/schema/yaml_reader.h"

namespace mm::scenario::detail {

// duration_s and task.trajectory.duration_s (one lap). At least one 8 ms control period: a
// shorter run has no tick at all (lround(duration / dt) = 0) and reports all-zero metrics. At
// most sim::kMaxDurationS = 1e6 s (11.6 days): 1.25e8 ticks (mm/sim/config.h says why).
using sim::kMaxDurationS;
inline constexpr Limit kRunDuration{0.008, kMaxDurationS, "s",
                                    "scenario limit: one 8 ms control tick to 1.25e8 ticks"};
inline constexpr Limit kLapDuration{0.008, kMaxDurationS, "s",
                                    "scenario limit: one 8 ms control tick to the longest run"};

// The limits the sim's configs declare with their fields (mm/sim/config.h): a step after the
// longest run, the timestep's substeps, the sensors' rates, the servo's response, the lists
// scanned every tick (the file's size bounds them otherwise; --set cannot add items).
using sim::kListWhy;
using sim::kMaxListItems;
using sim::kScheduleTime;
using sim::kSensorRate;
using sim::kServoFrequency;
using sim::kTimestep;

}  // namespace mm::scenario::detail
