// mmsim suite: every scenario of a folder in parallel, a table and suite_summary.csv.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "interrupt.h"
#include "job_pool.h"
#include "progress.h"

namespace mm::cli {

namespace fs = std::filesystem;
using scenario::RunSummary;
using scenario::Scenario;

int SuiteCommand(const SuiteArgs& args) {
  if (args.video) CheckVideoSupport();
  const std::vector<std::string> files = FindScenarioFiles(args.dir, args.recursive);

  // Load everything first: a bad file is reported at once, before minutes of running.
  std::vector<std::unique_ptr<Job>> jobs;
  std::map<std::string, std::string> name_to_file;
  for (const std::string& file : files) {
    jobs.push_back(LoadJob(file, args.overrides, args.out_dir, &name_to_file));
    jobs.back()->video = args.video;
  }
  if (args.video) CheckCameraOfFirstScenario(args.video_options.camera, jobs);
  CheckBatchSpace("suite", jobs, args.video_options, args.out_dir);
  const auto suite_start = Clock::now();
  RunPool(jobs, args.jobs, args.progress, args.video_options, args.out_dir);
  std::size_t runnable = 0;
  for (const auto& job : jobs) runnable += job->state != JobState::kBadFile;

  // Summary table.
  const std::vector<std::string> metrics = KeyMetrics(jobs);
  std::vector<std::string> header = {"scenario", "status", "wall_s", "real_time"};
  header.insert(header.end(), metrics.begin(), metrics.end());
  std::vector<std::vector<std::string>> rows;
  const JobCounts counts = CountJobs(jobs);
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
  std::printf("\n%s\n", Table(header, rows).c_str());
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

}  // namespace mm::cli
