// Output files that are either complete or absent: everything is written under a temporary
// name ("<path>.tmp") and renamed into place only when finished, so an interrupted run never
// leaves a file that looks complete.
#pragma once

#include <cstddef>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "mm/scenario/metrics/named_metrics.h"

namespace mm::scenario {

/// Writes `value` as a CSV field: printf's "%.9g" (9 significant digits, enough for a float
/// and for every logged quantity at its sensor resolution), locale-independent, and "nan",
/// "inf", "-inf" for the non-finite values. Returns the number of chars written into `out`,
/// which must hold kMaxNumberChars.
constexpr std::size_t kMaxNumberChars = 32;
std::size_t FormatCsvNumber(double value, char* out);

/// The longest text FormatCsvNumber writes: 16 chars, "-1.23456789e-100" (sign, 9 digits,
/// '.', a 3-digit exponent). Any value of magnitude >= 1e-99 takes at most 15 ("-0.000123456789",
/// "-1.23456789e-05"). The output-size estimate (output_estimate.h) builds on it.
constexpr std::size_t kLongestNumberChars = 16;

/// `s` as an RFC 4180 CSV field: in double quotes, inner quotes doubled (for text columns of
/// the summary tables; CsvWriter's own columns are numbers).
std::string CsvQuoted(std::string s);

/// A CSV file for the 125 Hz loop: a header of column names (units in the names: "t_s",
/// "ee_pos_err_m"), then rows of doubles. Rows go into a preallocated buffer that is flushed
/// to "<path>.tmp" when full; AppendRow never allocates. Commit() renames the file to `path`;
/// destroying the writer without Commit() removes the temporary file.
class CsvWriter {
 public:
  /// Opens "<path>.tmp" and writes the header. Throws std::invalid_argument for an empty
  /// column list or a name holding ',', '"' or a line break; std::runtime_error naming the
  /// file if it cannot be opened.
  CsvWriter(std::string path, std::vector<std::string> columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Appends one row; `count` must equal num_columns() (std::invalid_argument otherwise: a
  /// programming error). Throws std::runtime_error if the disk write fails, or after Commit().
  void AppendRow(const double* values, std::size_t count);
  void AppendRow(std::initializer_list<double> values) { AppendRow(values.begin(), values.size()); }
  template <typename Vector>  // std::vector<double>, std::array, Eigen vectors
  void AppendRow(const Vector& values) {
    AppendRow(values.data(), static_cast<std::size_t>(values.size()));
  }

  /// Flushes, closes and renames "<path>.tmp" to `path`. Throws std::runtime_error on failure.
  void Commit();

  const std::string& path() const { return path_; }
  std::size_t num_columns() const { return columns_.size(); }
  long num_rows() const { return num_rows_; }
  bool committed() const { return committed_; }

 private:
  void Flush();

  std::string path_;
  std::string temp_path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  long num_rows_ = 0;
  bool committed_ = false;
};

/// Writes `text` to "<path>.tmp" and renames it to `path`. Throws std::runtime_error naming
/// the file on failure (and leaves no temporary file behind).
void WriteFileAtomically(const std::string& path, const std::string& text);

/// metrics.csv: one header row of metric names, one row of values (FormatCsvNumber), written
/// atomically.
void WriteMetricsCsv(const std::string& path, const Metrics& metrics);

}  // namespace mm::scenario
