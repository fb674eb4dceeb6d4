#include "mm/scenario/output_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mm/scenario/csv.h"
#include "mm/scenario/run_configs.h"
#include "mm/scenario/runner.h"

namespace mm::scenario {
namespace {

// Columns that only ever hold small integers (codes, counts, flags; see runner.cc). A column
// not listed counts as real-valued, the longest case, so a new column keeps the bound valid.
bool IsIntegerColumn(const std::string& name) {
  static const char* const kIntegers[] = {
      "qp1_status",    "qp1_iterations", "qp2_status",   "qp2_iterations",  "active_constraints",
      "obstacle_rows", "fallback",       "push_contact", "perturbation_on", "obstacles_seen"};
  for (const char* n : kIntegers) {
    if (name == n) return true;
  }
  return false;
}

int Digits(std::uint64_t n) {
  int d = 1;
  while (n >= 10) n /= 10, ++d;
  return d;
}

// The longest text of t_s = k dt <= duration: "%.9g" prints t < 1e9 in fixed notation, at
// most 9 digits and the '.'.
std::uint64_t TimeChars(double duration_s) { return duration_s < 1e9 ? 10 : kLongestNumberChars; }

// Bytes of a header line: the names, the commas, the newline.
std::uint64_t HeaderBytes(const std::vector<std::string>& columns) {
  std::uint64_t bytes = columns.size();
  for (const std::string& c : columns) bytes += c.size();
  return bytes;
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
    const std::uint64_t int_chars =
        1 + Digits(std::max<std::uint64_t>(
                999, static_cast<std::uint64_t>(std::max(0, s.controller.qp.max_iterations))));
    const std::vector<std::string> columns = TimeseriesColumnNames(s);
    std::uint64_t row = 0;  // each value and its ',' or '\n'
    for (const std::string& c : columns) {
      const std::uint64_t chars = c == "t_s"           ? TimeChars(s.duration_s)
                                  : IsIntegerColumn(c) ? int_chars
                                                       : kLongestNumberChars;
      row += chars + 1;
    }
    e.timeseries_csv = HeaderBytes(columns) + e.timeseries_rows * row;
    e.timing_csv = HeaderBytes({"t_s", "solve_time_us"}) +
                   e.timeseries_rows * (TimeChars(s.duration_s) + 1 + kLongestNumberChars + 1);
  }
  if (s.outputs.metrics) {
    // About 40 metrics of names under 40 chars, plus three per obstacle post (runner.cc):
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
