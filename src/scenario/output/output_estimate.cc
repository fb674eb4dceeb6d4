#include "mm/scenario/output/output_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mm/scenario/output/csv.h"
#include "mm/scenario/experiment/run_configs.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/output/state_record.h"
#include "mm/scenario/output/timeseries.h"

namespace mm::scenario {
namespace {

int Digits(std::uint64_t n) {
  int d = 1;
  while (n >= 10) n /= 10, ++d;
  return d;
}

// The longest text of t_s = k dt <= duration: "%.9g" prints t < 1e9 in fixed notation, at
// most 9 digits and the '.'.
std::uint64_t TimeChars(double duration_s) { return duration_s < 1e9 ? 10 : kLongestNumberChars; }

// Bytes of a CSV of `rows` rows: the header (names, commas, newline), then per row each value
// and its ',' or '\n', by the longest text its column's kind can take.
std::uint64_t CsvBytes(const std::vector<TimeseriesColumn>& columns, std::uint64_t rows,
                       std::uint64_t time_chars, std::uint64_t int_chars) {
  std::uint64_t header = 0, row = 0;
  for (const TimeseriesColumn& c : columns) {
    header += c.name.size() + 1;
    const std::uint64_t chars = c.kind == ColumnKind::kTime      ? time_chars
                                : c.kind == ColumnKind::kInteger ? int_chars
                                                                 : kLongestNumberChars;
    row += chars + 1;
  }
  return header + rows * row;
}

// states.bin: every tick, not every Nth; at most the perception's memory of circles (twice
// lidar.capacity, perception.cc) and every kScanStride-th beam of a scan, with the lidar on.
std::uint64_t StatesBytes(const Scenario& s, double ticks) {
  const RunConfigs configs = DeriveRunConfigs(s);
  const sim::World world = MakeWorld(s);
  int obstacles = 0, points = 0;
  if (configs.lidar_enabled) {
    obstacles = 2 * s.lidar.capacity;
    const int beams = world.MakeLidar(configs.lidar).num_beams();
    points = (beams + TickOverlay::kScanStride - 1) / TickOverlay::kScanStride;
  }
  return StateRecordBytesBound(static_cast<std::uint64_t>(std::min(ticks, 1e15)),
                               world.model()->nq, world.model()->nmocap, obstacles, points);
}

}  // namespace

OutputEstimate EstimateOutputBytes(const Scenario& s) {
  OutputEstimate e;
  e.scenario_yaml = ToYaml(s).size();
  const double dt = ControlPeriodS(s);
  // As RunScenario counts: lround(duration / dt) ticks, every Nth one written. In double, so
  // that an absurd duration cannot overflow before the loader's bound is checked elsewhere.
  const double ticks = std::round(s.duration_s / dt);
  const double every = std::max(1, s.outputs.timeseries_every);
  const double rows = std::ceil(ticks / every);
  e.timeseries_rows = static_cast<std::uint64_t>(std::min(rows, 1e18));
  if (s.outputs.timeseries) {
    // Integers: iteration counts up to qp.max_iterations, counts of constraints and obstacles
    // (below 1000 for the 9-joint robot and lidar.capacity <= 256), and -1 for "no QP2".
    const int max_iterations = DeriveRunConfigs(s).controller.qp.max_iterations;
    const std::uint64_t int_chars =
        1 + Digits(std::max<std::uint64_t>(
                999, static_cast<std::uint64_t>(std::max(0, max_iterations))));
    const std::uint64_t time_chars = TimeChars(s.duration_s);
    e.timeseries_csv =
        CsvBytes(TimeseriesColumns(PartsOf(s)), e.timeseries_rows, time_chars, int_chars);
    e.timing_csv = CsvBytes(TimingColumns(), e.timeseries_rows, time_chars, int_chars);
  }
  if (s.outputs.states) e.states_bin = StatesBytes(s, ticks);
  if (s.outputs.metrics) {
    // About 40 metrics of names under 40 chars, plus one per obstacle post (obstacle_metrics.h):
    // 8 kB and 3 x (name + value) per post hold them with room to spare.
    e.metrics_csv = 8192 + 3 * 64 * s.environment.obstacles.size();
  }
  return e;
}

std::string FormatBytes(std::uint64_t bytes) {
  static const char* const kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  double v = static_cast<double>(bytes);
  int unit = 0;
  while (v >= 999.5 && unit < 6) v /= 1000.0, ++unit;
  char text[32];
  if (unit == 0) {
    std::snprintf(text, sizeof text, "%.0f B", v);
  } else {
    std::snprintf(text, sizeof text,
                  v < 9.995   ? "%.2f %s"
                  : v < 99.95 ? "%.1f %s"
                              : "%.0f %s",
                  v, kUnits[unit]);
  }
  return text;
}

}  // namespace mm::scenario
