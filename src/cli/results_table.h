// The one writer of mmsim's result tables. CsvTable is the table itself: fixed columns, then
// groups of named columns, each group the union of its rows' names in the order first seen
// (blank where a row has none). ResultsTable is the table of a batch's runs (suite_summary.csv,
// sweep.csv, runs.csv): the columns a command chooses, then one column per metric any run
// produced; one row per finished run (Finished: an interrupted batch's table covers the runs
// that ran to their end). `study merge` writes trials.csv and summary.csv with CsvTable.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "job.h"

namespace mm::cli {

/// The value of metric `name`, if the run produced it.
std::optional<double> FindMetric(const scenario::Metrics& metrics, const std::string& name);

/// A number as every CSV of mmsim writes it (scenario::FormatCsvNumber).
std::string CsvNumber(double value);

class CsvTable {
 public:
  /// One row's values of one group: (column name, cell text).
  using Named = std::vector<std::pair<std::string, std::string>>;

  /// The fixed columns' headers, written as given (CsvQuoted one that may hold a comma).
  explicit CsvTable(std::vector<std::string> header);

  /// A group of named columns after the fixed ones and the earlier groups; returns its index.
  /// Its columns are `names`, then every other name a row brings, in the order first seen;
  /// `quote_names`: the header CsvQuoted them.
  std::size_t AddGroup(std::vector<std::string> names = {}, bool quote_names = false);

  /// A row: one cell per fixed column (throws std::logic_error otherwise), then up to one
  /// Named per group, in group order (a group left out is blank).
  void AddRow(std::vector<std::string> cells, std::vector<Named> groups = {});

  /// The columns of group `g`, as they are after the rows added so far.
  const std::vector<std::string>& names(std::size_t g) const { return groups_.at(g).names; }

  /// The header line and one line per row.
  std::string Csv() const;
  /// Csv() into `path`, atomically (scenario::WriteFileAtomically).
  void Write(const std::string& path) const;

 private:
  struct Group {
    std::vector<std::string> names;
    bool quote = false;
  };
  struct Row {
    std::vector<std::string> cells;
    std::vector<Named> groups;
  };
  std::vector<std::string> header_;
  std::vector<Group> groups_;
  std::vector<Row> rows_;
};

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
  CsvTable Table() const;

  const Jobs& jobs_;
  std::vector<std::string> headers_;
  std::vector<Cell> cells_;
  std::vector<std::string> metric_names_;
  bool with_metrics_ = false;
};

}  // namespace mm::cli
