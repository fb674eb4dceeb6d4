// mmsim sweep: a grid of --param values over one scenario, one table (sweep.csv).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch_checks.h"
#include "batch_outcome.h"
#include "commands.h"
#include "common_flags.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "job_pool.h"
#include "mm/scenario/output/csv.h"
#include "progress.h"
#include "results_table.h"
#include "sweep_grid.h"
#include "wall_clock.h"

namespace mm::cli {

namespace {

namespace fs = std::filesystem;
using scenario::CsvQuoted;

struct SweepArgs {
  std::string file;
  std::vector<std::string> params;  // "key.path=v1,v2,..." (commas inside [] kept)
  std::string out_dir = "results";
  int jobs = 0;
  std::vector<std::string> overrides;  // --set, applied before the grid values
  bool quiet = false;
};

// A grid the command line got wrong is a usage error (exit 2), found before any load.
std::vector<SweepPoint> GridOrUsageError(const std::vector<std::string>& params) {
  if (params.empty()) throw UsageError("sweep: give at least one --param");
  try {
    return SweepGrid(params);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// sweep.csv: the parameter values, the run's name and status, its wall time, every metric.
ResultsTable SweepCsv(const Jobs& jobs, const std::vector<SweepPoint>& grid,
                      const std::string& base_name) {
  ResultsTable table(jobs);
  for (std::size_t k = 0; k < grid.front().keys.size(); ++k) {
    table.Column(CsvQuoted(grid.front().keys[k]),
                 [&grid, k](const Job&, std::size_t i) { return CsvQuoted(grid[i].values[k]); });
  }
  table
      .Column("name",
              [&grid, base_name](const Job&, std::size_t i) {
                return CsvQuoted(base_name + grid[i].suffix);
              })
      .Column("status", [](const Job& job, std::size_t) { return StateName(job.state); })
      .Column("wall_time_s",
              [](const Job& job, std::size_t) {
                return job.state == JobState::kOk ? CsvNumber(job.summary.wall_time_s) : "";
              })
      .WithMetrics();
  return table;
}

// The table on stdout: the parameter values, the status and the headline metrics present.
std::string SweepConsoleTable(const Jobs& jobs, const std::vector<SweepPoint>& grid,
                              const std::vector<std::string>& metric_names) {
  std::vector<std::string> shown = {"rms_pos_err_mm", "rms_ori_err_rad", "mean_manipulability",
                                    "min_clearance_m", "qp_failures"};
  shown.erase(std::remove_if(shown.begin(), shown.end(),
                             [&](const std::string& n) {
                               return std::find(metric_names.begin(), metric_names.end(), n) ==
                                      metric_names.end();
                             }),
              shown.end());
  std::vector<std::string> header = grid.front().keys;
  header.push_back("status");
  header.insert(header.end(), shown.begin(), shown.end());
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = *jobs[i];
    std::vector<std::string> row = grid[i].values;
    row.push_back(StateName(job.state));
    for (const std::string& n : shown) {
      const auto v = job.state == JobState::kOk ? FindMetric(job.summary.metrics, n) : std::nullopt;
      row.push_back(v ? FormatValue(*v) : "-");
    }
    rows.push_back(std::move(row));
  }
  return Table(header, rows);
}

int SweepCommand(const SweepArgs& args) {
  const std::vector<SweepPoint> grid = GridOrUsageError(args.params);
  // The base scenario first: a bad file or override is reported before any run.
  const scenario::Scenario base = scenario::LoadScenarioFile(args.file, args.overrides);
  const std::string root = (fs::path(args.out_dir) / base.name).string();
  Jobs jobs;
  std::map<std::string, std::string> name_to_file;
  for (const SweepPoint& point : grid) {
    std::vector<std::string> overrides = point.Overrides(args.overrides);
    overrides.push_back("name=" + base.name + point.suffix);
    jobs.push_back(LoadJob(args.file, overrides, root, &name_to_file));
  }
  // A grid value the schema refuses is a usage error: LoadJob printed it; run nothing.
  for (const auto& job : jobs) {
    if (job->state == JobState::kBadFile) return kExitUsage;
  }
  CheckBatchSpace("sweep " + base.name, jobs, VideoOptions{}, args.out_dir);
  const auto start = Clock::now();
  RunPool(jobs, args.jobs, !args.quiet, VideoOptions{}, root);

  const ResultsTable csv = SweepCsv(jobs, grid, base.name);
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + root + "': " + ec.message());
  const std::string csv_path = (fs::path(root) / "sweep.csv").string();
  csv.Write(csv_path);
  const JobCounts counts = CountJobs(jobs);
  std::printf("\n%s\n", SweepConsoleTable(jobs, grid, csv.metric_names()).c_str());
  std::printf("%zu grid points: %d ok, %d failed, %d bad%s; %.1f s wall\nSweep table: %s\n",
              jobs.size(), counts.ok, counts.failed, counts.bad_files,
              InterruptedNote(counts).c_str(), SecondsSince(start), csv_path.c_str());
  if (Interrupted()) ReportInterruptedBatch(jobs);
  return ExitCode(counts);
}

}  // namespace

Subcommand RegisterSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a scenario over a grid of parameter values, in parallel, into one table");
  sweep->add_option("FILE", args->file, "Scenario YAML file")->required();
  sweep
      ->add_option("--param,-p", args->params,
                   "KEY=v1,v2,... : a scenario key path and its values (repeat for a grid; "
                   "commas inside [] stay in one value)")
      ->required()
      ->allow_extra_args(false);
  sweep
      ->add_option("--out,-o", args->out_dir,
                   "Output folder; runs go to OUT/<name>/<name>_<key>-<value>.../, the table to "
                   "OUT/<name>/sweep.csv")
      ->capture_default_str();
  AddJobsOption(sweep, &args->jobs);
  AddSetOption(sweep, &args->overrides, " (every run)");
  AddNoProgressFlag(sweep, &args->quiet);
  return {sweep, [args] { return SweepCommand(*args); }};
}

}  // namespace mm::cli
