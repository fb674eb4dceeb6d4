// mmsim reproduce: every paper scenario (Tables for each seed, figures once), then report.md.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "interrupt.h"
#include "job_pool.h"
#include "mm/control/data_dir.h"
#include "mm/scenario/csv.h"
#include "progress.h"

#ifndef MMSIM_VERSION
#define MMSIM_VERSION "0.1.0"  // CMake passes project(VERSION)
#endif
#define MMSIM_VERSION_STRING MMSIM_VERSION

namespace mm::cli {

namespace fs = std::filesystem;
using scenario::CsvQuoted;
using scenario::RunSummary;
using scenario::Scenario;

namespace {

// One line of /proc/cpuinfo-style "key : value" text, or "".
std::string CpuModel() {
  std::FILE* f = std::fopen("/proc/cpuinfo", "r");
  if (f == nullptr) return "";
  char buf[512];
  std::string model;
  while (model.empty() && std::fgets(buf, sizeof buf, f)) {
    const std::string l(buf);
    if (l.rfind("model name", 0) == 0) {
      const auto colon = l.find(':');
      if (colon != std::string::npos) model = l.substr(colon + 2);
    }
  }
  std::fclose(f);
  while (!model.empty() && (model.back() == '\n' || model.back() == ' ')) model.pop_back();
  return model;
}

// Shell-quotes one argument for std::system.
std::string ShellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string DefaultPython() {
  if (const char* env = std::getenv("MMSIM_PYTHON"); env != nullptr && *env != '\0') return env;
  // Debian's interpreter has python3-matplotlib; a pyenv python3 on PATH may not.
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

}  // namespace

// The Fig. 10 grid: both formulations, w from 0 (the normalisation) to 1e4. The paper gives no
// values of w; in our units (the linear term w dt grad m' B u with m ~ 0.3) the Objective form
// starts to trade tracking for MI above w ~ 100, so the grid spans 0 .. 1e4.
const std::vector<std::string> kFig10Grid = {
    "controller.manipulability.mode=objective,constraint",
    "controller.manipulability.weight=0,10,100,300,1000,3000,10000"};

int ReproduceCommand(const ReproduceArgs& args) {
  if (args.video) CheckVideoSupport();
  const std::string source = control::DataDir();
  const std::string scen_dir =
      args.scenarios_dir.empty() ? source + "/scenarios/paper" : args.scenarios_dir;
  const std::string tools_dir = args.tools_dir.empty() ? source + "/tools" : args.tools_dir;
  const std::string python = args.python.empty() ? DefaultPython() : args.python;
  const std::string report_script = (fs::path(tools_dir) / "report.py").string();
  if (!fs::exists(report_script)) {
    throw std::runtime_error("reproduce: no report script " + report_script);
  }
  if (args.seeds.empty()) throw UsageError("--seeds: expected at least one seed");
  if (args.seeds.size() > kMaxSeeds) {
    throw UsageError("--seeds: " + std::to_string(args.seeds.size()) + " seeds; expected at most " +
                     std::to_string(kMaxSeeds) + " (each seed repeats every Table run)");
  }
  for (std::size_t i = 0; i < args.seeds.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (args.seeds[i] == args.seeds[j]) {
        throw UsageError("--seeds: the seed " + std::to_string(args.seeds[i]) +
                         " is given twice (each seed's runs go to their own folder)");
      }
    }
  }
  const std::vector<std::string> files = FindScenarioFiles(scen_dir, /*recursive=*/true);

  // Table scenarios (under a folder table*) once per seed, the paper averaging three runs;
  // every other scenario (the figures) once, with its own seed.
  std::vector<std::unique_ptr<Job>> jobs;
  std::vector<std::string> rel_files, groups;
  std::vector<long> job_seed;
  std::map<std::string, std::string> name_to_file;
  for (const std::string& file : files) {
    const std::string rel = fs::relative(file, scen_dir).generic_string();
    const bool table = rel.rfind("table", 0) == 0;
    if (table) {
      for (std::size_t k = 0; k < args.seeds.size(); ++k) {
        const std::uint64_t seed = args.seeds[k];
        std::vector<std::string> overrides = args.overrides;
        overrides.push_back("seed=" + std::to_string(seed));
        const std::string root =
            (fs::path(args.out_dir) / ("seed" + std::to_string(seed))).string();
        jobs.push_back(LoadJob(file, overrides, root, &name_to_file));
        Job& job = *jobs.back();
        job.video = args.video && k == 0;
        if (job.scenario) job.label = "seed" + std::to_string(seed) + "/" + job.scenario->name;
        rel_files.push_back(rel);
        groups.push_back("table");
        job_seed.push_back(static_cast<long>(seed));
      }
    } else if (rel.rfind("fig10", 0) == 0) {
      // Fig. 10 is a sweep: both formulations over the weights (see the scenario file).
      const std::string root = (fs::path(args.out_dir) / "figures").string();
      const std::string stem = fs::path(file).stem().string();
      for (const SweepPoint& point : SweepGrid(kFig10Grid)) {
        std::vector<std::string> overrides = args.overrides;
        for (std::size_t i = 0; i < point.keys.size(); ++i) {
          overrides.push_back(point.keys[i] + "=" + point.values[i]);
        }
        overrides.push_back("name=" + stem + point.suffix);
        jobs.push_back(LoadJob(file, overrides, root, &name_to_file));
        Job& job = *jobs.back();
        job.video = false;  // 14 runs of the same motion: no videos
        if (job.scenario) job.label = "figures/" + job.scenario->name;
        rel_files.push_back(rel);
        groups.push_back("figure");
        job_seed.push_back(job.scenario ? static_cast<long>(job.scenario->seed) : -1);
      }
    } else {
      const std::string root = (fs::path(args.out_dir) / "figures").string();
      jobs.push_back(LoadJob(file, args.overrides, root, &name_to_file));
      Job& job = *jobs.back();
      job.video = args.video;
      if (job.scenario) job.label = "figures/" + job.scenario->name;
      rel_files.push_back(rel);
      groups.push_back("figure");
      job_seed.push_back(job.scenario ? static_cast<long>(job.scenario->seed) : -1);
    }
  }

  if (args.video) CheckCameraOfFirstScenario(args.video_options.camera, jobs);
  CheckBatchSpace("reproduce", jobs, args.video_options, args.out_dir);
  const auto start = Clock::now();
  RunPool(jobs, args.jobs, args.progress, args.video_options, args.out_dir);
  const double wall = SecondsSince(start);

  // runs.csv: what ran where, for the report (paths relative to OUT).
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder '" + args.out_dir + "': " + ec.message());
  }
  char buf[scenario::kMaxNumberChars];
  auto number = [&](double v) { return std::string(buf, scenario::FormatCsvNumber(v, buf)); };
  std::string manifest =
      "name,group,seed,scenario,run_dir,status,wall_time_s,sim_time_s,video,error\n";
  const JobCounts counts = CountJobs(jobs);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = *jobs[i];
    if (!Finished(job)) continue;  // runs.csv: the runs that ran to their end
    const bool ok = job.state == JobState::kOk;
    const std::string name = job.scenario ? job.scenario->name : fs::path(job.file).stem().string();
    const std::string run_dir =
        job.scenario ? fs::relative(fs::path(job.out_root) / name, args.out_dir).generic_string()
                     : "";
    const bool has_video =
        ok && job.video && fs::exists(fs::path(job.out_root) / name / "video.mp4");
    manifest += CsvQuoted(name) + "," + groups[i] + "," + std::to_string(job_seed[i]) + "," +
                CsvQuoted(rel_files[i]) + "," + CsvQuoted(run_dir) + "," + StateName(job.state) +
                "," + (ok ? number(job.summary.wall_time_s) : "") + "," +
                (ok ? number(job.summary.sim_time_s) : "") + "," +
                (has_video ? CsvQuoted(run_dir + "/video.mp4") : "") + "," + CsvQuoted(job.error) +
                "\n";
  }
  const std::string manifest_path = (fs::path(args.out_dir) / "runs.csv").string();
  scenario::WriteFileAtomically(manifest_path, manifest);
  std::printf("%zu runs: %d ok, %d failed, %d bad files%s; %.1f s wall\n", jobs.size(), counts.ok,
              counts.failed, counts.bad_files, InterruptedNote(counts).c_str(), wall);
  if (Interrupted()) {
    // No report from a part of the runs: report.md (if any) is still the last complete one's.
    ReportInterruptedBatch(jobs);
    std::printf("report.md not updated (interrupted); runs.csv lists the finished runs\n");
    return ExitCode(counts);
  }

  // The report: tables, figures, plots (tools/report.py; matplotlib for the plots).
  std::string seeds;
  for (std::uint64_t seed : args.seeds) seeds += (seeds.empty() ? "" : ",") + std::to_string(seed);
  const int jobs_n =
      args.jobs > 0 ? args.jobs : static_cast<int>(std::thread::hardware_concurrency());
  const std::string cmd =
      ShellQuoted(python) + " " + ShellQuoted(report_script) + " " + ShellQuoted(args.out_dir) +
      " --scenarios " + ShellQuoted(scen_dir) + " --wall-time " + Format("%.1f", wall) +
      " --jobs " + std::to_string(jobs_n) + " --seeds " + seeds + " --version " +
      ShellQuoted(MMSIM_VERSION_STRING) + " --mujoco " + ShellQuoted(mj_versionString()) +
      " --cpu " + ShellQuoted(CpuModel()) + " --command " + ShellQuoted(args.command_line);
  std::fflush(stdout);
  const int status = std::system(cmd.c_str());
  if (status != 0) {
    std::fprintf(stderr, "mmsim: error: the report script failed (%s)\n", cmd.c_str());
    return kExitRunFailed;
  }
  std::printf("Report: %s\n", (fs::path(args.out_dir) / "report.md").string().c_str());
  return ExitCode(counts);
}

}  // namespace mm::cli
