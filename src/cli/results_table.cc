#include "results_table.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "mm/scenario/output/csv.h"

namespace mm::cli {
namespace {

// The first cell named `name`, or "" (blank) when the row has none.
const std::string& Find(const CsvTable::Named& named, const std::string& name) {
  static const std::string kBlank;
  for (const auto& [n, text] : named) {
    if (n == name) return text;
  }
  return kBlank;
}

}  // namespace

std::optional<double> FindMetric(const scenario::Metrics& metrics, const std::string& name) {
  for (const auto& m : metrics) {
    if (m.first == name) return m.second;
  }
  return std::nullopt;
}

std::string CsvNumber(double value) {
  char buf[scenario::kMaxNumberChars];
  return std::string(buf, scenario::FormatCsvNumber(value, buf));
}

CsvTable::CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

std::size_t CsvTable::AddGroup(std::vector<std::string> names, bool quote_names) {
  groups_.push_back({std::move(names), quote_names});
  return groups_.size() - 1;
}

void CsvTable::AddRow(std::vector<std::string> cells, std::vector<Named> groups) {
  if (cells.size() != header_.size() || groups.size() > groups_.size()) {
    throw std::logic_error("CsvTable: a row of " + std::to_string(cells.size()) + " cells and " +
                           std::to_string(groups.size()) + " groups under " +
                           std::to_string(header_.size()) + " columns and " +
                           std::to_string(groups_.size()) + " groups");
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<std::string>& names = groups_[g].names;
    for (const auto& kv : groups[g]) {
      if (std::find(names.begin(), names.end(), kv.first) == names.end()) names.push_back(kv.first);
    }
  }
  rows_.push_back({std::move(cells), std::move(groups)});
}

std::string CsvTable::Csv() const {
  std::string text;
  const auto cell = [&text](std::size_t column, const std::string& s) {
    if (column > 0) text += ',';
    text += s;
  };
  std::size_t c = 0;
  for (const std::string& h : header_) cell(c++, h);
  for (const Group& g : groups_) {
    for (const std::string& n : g.names) cell(c++, g.quote ? scenario::CsvQuoted(n) : n);
  }
  text += '\n';
  for (const Row& row : rows_) {
    c = 0;
    for (const std::string& s : row.cells) cell(c++, s);
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      for (const std::string& n : groups_[g].names) {
        cell(c++, g < row.groups.size() ? Find(row.groups[g], n) : std::string());
      }
    }
    text += '\n';
  }
  return text;
}

void CsvTable::Write(const std::string& path) const { scenario::WriteFileAtomically(path, Csv()); }

ResultsTable::ResultsTable(const Jobs& jobs) : jobs_(jobs) {
  for (const auto& job : jobs_) {
    for (const auto& m : job->summary.metrics) {
      if (std::find(metric_names_.begin(), metric_names_.end(), m.first) == metric_names_.end()) {
        metric_names_.push_back(m.first);
      }
    }
  }
}

ResultsTable& ResultsTable::Column(std::string header, Cell cell) {
  headers_.push_back(std::move(header));
  cells_.push_back(std::move(cell));
  return *this;
}

ResultsTable& ResultsTable::WithMetrics() {
  with_metrics_ = true;
  return *this;
}

CsvTable ResultsTable::Table() const {
  CsvTable table(headers_);
  if (with_metrics_) table.AddGroup(metric_names_);
  for (std::size_t i = 0; i < jobs_.size(); ++i) {
    const Job& job = *jobs_[i];
    if (!Finished(job)) continue;
    std::vector<std::string> cells;
    for (const Cell& c : cells_) cells.push_back(c(job, i));
    std::vector<CsvTable::Named> groups;
    if (with_metrics_) {
      CsvTable::Named& metrics = groups.emplace_back();
      for (const auto& [name, value] : job.summary.metrics)
        metrics.emplace_back(name, CsvNumber(value));
    }
    table.AddRow(std::move(cells), std::move(groups));
  }
  return table;
}

std::string ResultsTable::Csv() const { return Table().Csv(); }

void ResultsTable::Write(const std::string& path) const { Table().Write(path); }

}  // namespace mm::cli
