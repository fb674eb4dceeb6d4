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
// most 1e6 s (11.6 days): 1.25e8 ticks, and a time t <= 1e6 s is resolved to 1.2e-10 s, well
// inside the 1e-9 s slack with which the FT and lidar schedules compare sample times (at 1e7 s
// it would be 1.9e-9 s). The paper's longest run is 180 s.
inline constexpr double kMaxDurationS = 1e6;
inline constexpr Limit kRunDuration{0.008, kMaxDurationS, "s",
                                    "scenario limit: one 8 ms control tick to 1.25e8 ticks"};
inline constexpr Limit kLapDuration{0.008, kMaxDurationS, "s",
                                    "scenario limit: one 8 ms control tick to the longest run"};
// task.wrench_schedule[i].t_s: a step after the longest run could never apply.
inline constexpr Limit kScheduleTime{0.0, kMaxDurationS, "s", "scenario limit: the longest run"};

// sim.timestep_s: 1e-300 "divides" the control period exactly and would ask for 8e297 substeps.
// The upper bound is the control period itself, which the step must divide (checked next).
inline constexpr Limit kTimestep{sim::kMinTimestepS, std::numeric_limits<double>::infinity(), "s",
                                 "scenario limit: at most 800 physics steps per control period"};
// sim.ft_rate_hz and lidar.rate_hz.
inline constexpr Limit kSensorRate{sim::kMinSensorRateHz, sim::kMaxSensorRateHz, "Hz",
                                   "scenario limit: a sample every 10 s to every 0.1 ms"};
// sim.servo_frequency_hz; the upper bound is the servo's omega h <= 0.3 (ValidateWorldConfig).
inline constexpr Limit kServoFrequency{sim::kMinServoFrequencyHz,
                                       std::numeric_limits<double>::infinity(), "Hz",
                                       "scenario limit: a servo response within 10 s"};

// Lists whose items are scanned every control tick (the wrench schedule by DesiredWrench and
// ForceStepMetrics, the human's path by VirtualHuman::Leader, the posts by the clearance
// metrics, which also write one metric per post): 1000 keeps a tick's scan at microseconds; the
// paper's longest list has 5 items. The file's size bounds them otherwise (--set cannot add
// items).
inline constexpr std::size_t kMaxListItems = 1000;
inline constexpr const char* kListWhy = "scenario limit: it is scanned every control tick";

}  // namespace mm::scenario::detail
