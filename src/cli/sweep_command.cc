// mmsim sweep: a grid of --param values over one scenario, one table (sweep.csv).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "interrupt.h"
#include "job_pool.h"
#include "mm/scenario/csv.h"
#include "progress.h"

namespace mm::cli {

namespace fs = std::filesystem;
using scenario::CsvQuoted;
using scenario::RunSummary;
using scenario::Scenario;

namespace {

// Splits "a,b,[1,2],c" at the commas outside brackets and braces.
std::vector<std::string> SplitValues(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// A run-name-safe form of a value: letters, digits, '.', '-' kept, the rest '_'.
std::string NamePart(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-';
    out += ok ? c : '_';
  }
  return out;
}

}  // namespace

std::vector<SweepPoint> SweepGrid(const std::vector<std::string>& params) {
  // The size first, before any point is built: a grid of 20 parameters of 10 values would
  // otherwise allocate 1e20 points.
  double points = 1.0;
  std::string sizes;
  for (const std::string& param : params) {
    const auto eq = param.find('=');
    const double n = eq == std::string::npos
                         ? 1.0
                         : static_cast<double>(SplitValues(param.substr(eq + 1)).size());
    points *= n;
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(static_cast<long>(n));
  }
  if (points > static_cast<double>(kMaxSweepPoints)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.4g", points);
    throw std::invalid_argument("--param: the grid has " + sizes + " = " + count +
                                " points; expected at most " + std::to_string(kMaxSweepPoints) +
                                " (one run each)");
  }
  std::vector<SweepPoint> grid(1);
  for (const std::string& param : params) {
    const auto eq = param.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--param " + param + ": expected KEY=v1,v2,...");
    }
    const std::string key = param.substr(0, eq);
    std::vector<std::string> values = SplitValues(param.substr(eq + 1));
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i].empty()) throw std::invalid_argument("--param " + param + ": empty value");
      if (std::find(values.begin(), values.begin() + i, values[i]) != values.begin() + i) {
        throw std::invalid_argument("--param " + param + ": the value '" + values[i] +
                                    "' is given twice");
      }
    }
    const auto dot = key.rfind('.');
    const std::string short_key = dot == std::string::npos ? key : key.substr(dot + 1);
    std::vector<SweepPoint> next;
    for (const SweepPoint& point : grid) {
      for (const std::string& v : values) {
        SweepPoint p = point;
        p.keys.push_back(key);
        p.values.push_back(v);
        p.suffix += "_" + NamePart(short_key) + "-" + NamePart(v);
        next.push_back(std::move(p));
      }
    }
    grid = std::move(next);
  }
  return grid;
}

int SweepCommand(const SweepArgs& args) {
  if (args.params.empty()) throw std::invalid_argument("sweep: give at least one --param");
  const std::vector<SweepPoint> grid = SweepGrid(args.params);
  // The base scenario first: a bad file or override is reported before any run.
  const Scenario base = scenario::LoadScenarioFile(args.file, args.overrides);
  const std::string root = (fs::path(args.out_dir) / base.name).string();
  std::vector<std::unique_ptr<Job>> jobs;
  std::map<std::string, std::string> name_to_file;
  for (const SweepPoint& point : grid) {
    std::vector<std::string> overrides = args.overrides;
    for (std::size_t i = 0; i < point.keys.size(); ++i) {
      overrides.push_back(point.keys[i] + "=" + point.values[i]);
    }
    overrides.push_back("name=" + base.name + point.suffix);
    jobs.push_back(LoadJob(args.file, overrides, root, &name_to_file));
  }
  // A grid value the schema refuses is a usage error: report it (LoadJob printed it) and run
  // nothing.
  for (const auto& job : jobs) {
    if (job->state == JobState::kBadFile) return kExitUsage;
  }
  CheckBatchSpace("sweep " + base.name, jobs, VideoOptions{}, args.out_dir);
  const auto start = Clock::now();
  RunPool(jobs, args.jobs, args.progress, VideoOptions{}, root);

  // sweep.csv and the table.
  std::vector<std::string> names;
  for (const auto& job : jobs) {
    for (const auto& m : job->summary.metrics) {
      if (std::find(names.begin(), names.end(), m.first) == names.end()) names.push_back(m.first);
    }
  }
  char buf[scenario::kMaxNumberChars];
  auto number = [&](double v) { return std::string(buf, scenario::FormatCsvNumber(v, buf)); };
  std::string csv;
  for (const std::string& key : grid.front().keys) csv += CsvQuoted(key) + ",";
  csv += "name,status,wall_time_s";
  for (const std::string& n : names) csv += "," + n;
  csv += "\n";
  std::vector<std::string> shown = {"rms_pos_err_mm", "rms_ori_err_rad", "mean_manipulability",
                                    "min_clearance_m", "qp_failures"};
  shown.erase(std::remove_if(shown.begin(), shown.end(),
                             [&](const std::string& n) {
                               return std::find(names.begin(), names.end(), n) == names.end();
                             }),
              shown.end());
  std::vector<std::string> header;
  for (const std::string& key : grid.front().keys) header.push_back(key);
  header.push_back("status");
  header.insert(header.end(), shown.begin(), shown.end());
  std::vector<std::vector<std::string>> rows;
  const JobCounts counts = CountJobs(jobs);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = *jobs[i];
    const bool ok = job.state == JobState::kOk;
    std::vector<std::string> row;
    for (const std::string& v : grid[i].values) row.push_back(v);
    if (Finished(job)) {  // sweep.csv: the points that ran to their end
      for (const std::string& v : grid[i].values) csv += CsvQuoted(v) + ",";
      csv += CsvQuoted(base.name + grid[i].suffix) + "," + StateName(job.state) + "," +
             (ok ? number(job.summary.wall_time_s) : "");
      for (const std::string& n : names) {
        const auto v = FindMetric(job.summary.metrics, n);
        csv += "," + (v ? number(*v) : "");
      }
      csv += "\n";
    }
    row.push_back(StateName(job.state));
    for (const std::string& n : shown) {
      const auto v = ok ? FindMetric(job.summary.metrics, n) : std::nullopt;
      row.push_back(v ? FormatValue(*v) : "-");
    }
    rows.push_back(std::move(row));
  }
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + root + "': " + ec.message());
  const std::string csv_path = (fs::path(root) / "sweep.csv").string();
  scenario::WriteFileAtomically(csv_path, csv);
  std::printf("\n%s\n", Table(header, rows).c_str());
  std::printf("%zu grid points: %d ok, %d failed, %d bad%s; %.1f s wall\nSweep table: %s\n",
              jobs.size(), counts.ok, counts.failed, counts.bad_files,
              InterruptedNote(counts).c_str(), SecondsSince(start), csv_path.c_str());
  if (Interrupted()) ReportInterruptedBatch(jobs);
  return ExitCode(counts);
}

}  // namespace mm::cli
