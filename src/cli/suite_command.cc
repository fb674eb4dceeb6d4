// mmsim suite: every scenario of a folder in parallel, a table and suite_summary.csv.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "batch_checks.h"
#include "batch_outcome.h"
#include "commands.h"
#include "common_flags.h"
#include "interrupt.h"
#include "job_pool.h"
#include "mm/scenario/output/csv.h"
#include "progress.h"
#include "results_table.h"
#include "scenario_files.h"
#include "video_flags.h"
#include "wall_clock.h"

namespace mm::cli {

namespace {

namespace fs = std::filesystem;
using scenario::CsvQuoted;

struct SuiteArgs {
  std::string dir;
  std::string out_dir = "results";
  int jobs = 0;  // worker threads; 0: the hardware's
  std::vector<std::string> overrides;
  bool recursive = false;
  bool quiet = false;
  bool video = false;  // record OUT/<name>/video.mp4 for every run
  VideoFlags video_flags;
};

// The metrics shown in the table on stdout: the paper's headline numbers when present, else
// the first four.
std::vector<std::string> KeyMetrics(const Jobs& jobs) {
  const std::vector<std::string> preferred = {"rms_pos_err_mm", "rms_ori_err_rad", "mean_effort",
                                              "qp_failures"};
  std::vector<std::string> available;
  for (const auto& job : jobs) {
    if (job->state != JobState::kOk) continue;
    for (const auto& m : job->summary.metrics) {
      if (std::find(available.begin(), available.end(), m.first) == available.end()) {
        available.push_back(m.first);
      }
    }
  }
  std::vector<std::string> out;
  for (const std::string& name : preferred) {
    if (std::find(available.begin(), available.end(), name) != available.end()) {
      out.push_back(name);
    }
  }
  for (std::size_t i = 0; out.empty() && i < available.size() && i < 4; ++i) {
    out.push_back(available[i]);
  }
  return out;
}

std::string SuiteConsoleTable(const Jobs& jobs) {
  const std::vector<std::string> metrics = KeyMetrics(jobs);
  std::vector<std::string> header = {"scenario", "status", "wall_s", "real_time"};
  header.insert(header.end(), metrics.begin(), metrics.end());
  std::vector<std::vector<std::string>> rows;
  for (const auto& job : jobs) {
    const JobState st = job->state;
    const std::string name =
        job->scenario ? job->scenario->name : fs::path(job->file).stem().string();
    std::vector<std::string> row = {name, StateName(st)};
    if (st == JobState::kOk) {
      row.push_back(Format("%.2f", job->summary.wall_time_s));
      row.push_back(RealTimeFactor(job->summary.sim_time_s, job->summary.wall_time_s));
      for (const std::string& m : metrics) {
        const auto v = FindMetric(job->summary.metrics, m);
        row.push_back(v ? FormatValue(*v) : "-");
      }
    }
    rows.push_back(std::move(row));
  }
  return Table(header, rows);
}

// suite_summary.csv: the scenario's name ("" for a bad file), file, status, wall and simulated
// time of a run that finished, every metric.
void WriteSuiteCsv(const std::string& path, const Jobs& jobs) {
  auto if_ok = [](const Job& job, double value) {
    return job.state == JobState::kOk ? CsvNumber(value) : "";
  };
  ResultsTable(jobs)
      .Column("name", [](const Job& job,
                         std::size_t) { return CsvQuoted(job.scenario ? job.scenario->name : ""); })
      .Column("file", [](const Job& job, std::size_t) { return CsvQuoted(job.file); })
      .Column("status", [](const Job& job, std::size_t) { return StateName(job.state); })
      .Column("wall_time_s",
              [if_ok](const Job& job, std::size_t) { return if_ok(job, job.summary.wall_time_s); })
      .Column("sim_time_s",
              [if_ok](const Job& job, std::size_t) { return if_ok(job, job.summary.sim_time_s); })
      .WithMetrics()
      .Write(path);
}

int SuiteCommand(const SuiteArgs& args, const VideoOptions& video_options) {
  if (args.video) CheckVideoSupport();
  const std::vector<std::string> files = FindScenarioFiles(args.dir, args.recursive);

  // Load everything first: a bad file is reported at once, before minutes of running.
  Jobs jobs;
  std::map<std::string, std::string> name_to_file;
  for (const std::string& file : files) {
    jobs.push_back(LoadJob(file, args.overrides, args.out_dir, &name_to_file));
    jobs.back()->video = args.video;
  }
  if (args.video) CheckCameraOfFirstScenario(video_options.camera, jobs);
  CheckBatchSpace("suite", jobs, video_options, args.out_dir);
  const auto suite_start = Clock::now();
  RunPool(jobs, args.jobs, !args.quiet, video_options, args.out_dir);
  const std::size_t runnable = std::count_if(
      jobs.begin(), jobs.end(), [](const auto& job) { return job->state != JobState::kBadFile; });

  const JobCounts counts = CountJobs(jobs);
  std::printf("\n%s\n", SuiteConsoleTable(jobs).c_str());
  std::printf("%zu scenarios: %d ok, %d failed, %d bad files%s; %.1f s wall\n", jobs.size(),
              counts.ok, counts.failed, counts.bad_files, InterruptedNote(counts).c_str(),
              SecondsSince(suite_start));
  if (Interrupted()) ReportInterruptedBatch(jobs);
  if (runnable > 0) {
    std::error_code ec;
    fs::create_directories(args.out_dir, ec);
    const std::string csv = (fs::path(args.out_dir) / "suite_summary.csv").string();
    WriteSuiteCsv(csv, jobs);
    std::printf("Outputs: %s/ (summary: %s)\n", args.out_dir.c_str(), csv.c_str());
  }
  return ExitCode(counts);
}

}  // namespace

Subcommand RegisterSuiteCommand(CLI::App& app) {
  auto args = std::make_shared<SuiteArgs>();
  CLI::App* suite = app.add_subcommand(
      "suite",
      "Run every *.yaml scenario in a folder, in parallel (a reproduce.yaml at its top is the "
      "reproduce plan and is left out)");
  suite->add_option("DIR", args->dir, "Folder of scenario files")->required();
  suite->add_option("--out,-o", args->out_dir, "Output folder; each run goes to OUT/<name>/")
      ->capture_default_str();
  AddJobsOption(suite, &args->jobs);
  suite->add_flag("--recursive,-r", args->recursive, "Also look in sub-folders");
  AddSetOption(suite, &args->overrides, " (every scenario)");
  AddNoProgressFlag(suite, &args->quiet);
  suite->add_flag("--video", args->video, "Also record OUT/<name>/video.mp4 for every run");
  args->video_flags.Register(suite, sim::RenderQuality::kStandard);
  return {suite, [args] { return SuiteCommand(*args, args->video_flags.Options()); }};
}

}  // namespace mm::cli
