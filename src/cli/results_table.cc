#include "results_table.h"

#include <algorithm>
#include <utility>

#include "mm/scenario/csv.h"

namespace mm::cli {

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

std::string ResultsTable::Csv() const {
  std::string text;
  for (std::size_t c = 0; c < headers_.size(); ++c) text += (c ? "," : "") + headers_[c];
  if (with_metrics_) {
    for (const std::string& n : metric_names_) text += "," + n;
  }
  text += "\n";
  for (std::size_t i = 0; i < jobs_.size(); ++i) {
    const Job& job = *jobs_[i];
    if (!Finished(job)) continue;
    for (std::size_t c = 0; c < cells_.size(); ++c) text += (c ? "," : "") + cells_[c](job, i);
    if (with_metrics_) {
      for (const std::string& n : metric_names_) {
        const auto v = FindMetric(job.summary.metrics, n);
        text += "," + (v ? CsvNumber(*v) : "");
      }
    }
    text += "\n";
  }
  return text;
}

void ResultsTable::Write(const std::string& path) const {
  scenario::WriteFileAtomically(path, Csv());
}

}  // namespace mm::cli
