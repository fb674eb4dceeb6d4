// timeseries.csv (and timing.csv) from one column registry: each column is a name and a getter
// over the tick's record, so the header and the rows cannot drift apart. Everything in
// timeseries.csv is a function of the scenario and its seed (the same scenario gives a
// byte-identical file); wall-clock times go to timing.csv.
#pragma once

#include <string>
#include <vector>

#include "mm/scenario/output/csv.h"
#include "mm/scenario/run_parts.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/experiment/tick_record.h"

namespace mm::scenario {

/// What text a column's values take, for the output-size bound (output_estimate.h).
enum class ColumnKind {
  kTime,     ///< t = k dt
  kInteger,  ///< codes, counts, flags: small integers
  kReal,     ///< anything else
};

struct TimeseriesColumn {
  std::string name;                         ///< with its unit: "t_s", "fz_N"
  double (*get)(const TickRecord&, int i);  ///< the value at one tick
  int i = 0;                                ///< passed to get (a joint, an axis)
  ColumnKind kind = ColumnKind::kReal;
};

/// The columns of timeseries.csv, in order: the optional groups only for the parts the run
/// has, so the pose-tracking runs keep their columns.
std::vector<TimeseriesColumn> TimeseriesColumns(const RunParts& parts);

/// The columns of timing.csv: t_s, solve_time_us (the QP's wall time).
std::vector<TimeseriesColumn> TimingColumns();

/// A CSV of registry columns. Built at start-up; Append never allocates.
class Timeseries {
 public:
  /// Opens "<path>.tmp" (CsvWriter: removed unless committed).
  Timeseries(std::string path, std::vector<TimeseriesColumn> columns);

  /// One row: every column's getter on `tick`.
  void Append(const TickRecord& tick);

  /// Renames the file into place (CsvWriter::Commit).
  void Commit() { writer_.Commit(); }

  long num_rows() const { return writer_.num_rows(); }

 private:
  std::vector<TimeseriesColumn> columns_;
  std::vector<double> row_;
  CsvWriter writer_;
};

}  // namespace mm::scenario
