// The one CSV table of a batch's runs (suite_summary.csv, sweep.csv, runs.csv): the columns a
// command chooses, then one column per metric any run produced, in the order first seen (blank
// where a run has none). One row per finished run (Finished: an interrupted batch's table
// covers the runs that ran to their end).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "job.h"

namespace mm::cli {

/// The value of metric `name`, if the run produced it.
std::optional<double> FindMetric(const scenario::Metrics& metrics, const std::string& name);

/// A number as every CSV of mmsim writes it (scenario::FormatCsvNumber).
std::string CsvNumber(double value);

class ResultsTable {
 public:
  /// The text of one cell: the job and its index in the batch.
  using Cell = std::function<std::string(const Job& job, std::size_t index)>;

  /// Collects the union of the jobs' metric names once; `jobs` must outlive the table.
  explicit ResultsTable(const Jobs& jobs);

  /// Appends a column; `header` is written as given (CsvQuoted it if it may hold a comma).
  ResultsTable& Column(std::string header, Cell cell);
  /// Ends the row with the metric columns (off by default: runs.csv has none).
  ResultsTable& WithMetrics();

  /// The metric names in column order, for the tables printed beside the CSV.
  const std::vector<std::string>& metric_names() const { return metric_names_; }

  /// The header line and one line per finished job.
  std::string Csv() const;
  /// Csv() into `path`, atomically (scenario::WriteFileAtomically).
  void Write(const std::string& path) const;

 private:
  const Jobs& jobs_;
  std::vector<std::string> headers_;
  std::vector<Cell> cells_;
  std::vector<std::string> metric_names_;
  bool with_metrics_ = false;
};

}  // namespace mm::cli
