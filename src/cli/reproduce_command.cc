// mmsim reproduce: the runs of the scenarios folder's plan (reproduce.yaml: the Tables for each
// seed, the figures once, the Fig. 10 grid) and of the fault folder's plan (each fault scenario
// and its fault-free twin), then runs.csv and report.md.
//
// The fault runs are a second plan, not entries of the paper's: their files live in a sibling
// folder (scenarios/faults beside scenarios/paper), and the plan reader already says which
// files run where. All the fault plan needs that the paper's does not is the group `faults` and
// the entry key `fault_free_twin` (the same file again with faults=[]). Both plans' runs go
// into one batch, so they share the worker pool, runs.csv and the report.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "batch_checks.h"
#include "batch_outcome.h"
#include "commands.h"
#include "common_flags.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "job_pool.h"
#include "mm/control/data_dir.h"
#include "mm/scenario/output/csv.h"
#include "progress.h"
#include "report_script.h"
#include "reproduce_plan.h"
#include "results_table.h"
#include "scenario_files.h"
#include "sweep_grid.h"
#include "video_flags.h"
#include "wall_clock.h"

namespace mm::cli {

namespace {

namespace fs = std::filesystem;
using scenario::CsvQuoted;

/// --seeds: at most this many (each seed repeats every run of a per-seed plan entry).
constexpr std::size_t kMaxSeeds = 100;
/// A plan makes at most this many runs (the paper's makes 78 with three seeds): each is loaded
/// before the first starts, and 1e5 runs of 20 s are weeks of a 2-core machine.
constexpr long kMaxRuns = 100000;

struct ReproduceArgs {
  std::string out_dir = "results";
  std::string scenarios_dir;  // default: DataDir()/scenarios/paper
  std::string faults_dir;     // default: "faults" beside scenarios_dir, if it has a reproduce.yaml
  bool no_faults = false;
  std::vector<std::uint64_t> seeds = {1, 2, 3};  // the Table runs, averaged as in the paper
  int jobs = 0;
  std::vector<std::string> overrides;  // applied to every run (e.g. duration_s=0.5 for tests)
  bool quiet = false;
  bool video = false;  // an MP4 for the runs the plan records
  VideoFlags video_flags;
  std::string python;  // interpreter for tools/report.py; "": $MMSIM_PYTHON or /usr/bin/python3
  std::string command_line;  // for the report
};

// What runs.csv says of a job beside its result.
struct PlannedRun {
  std::string rel_file;  // below the scenarios folder
  std::string group;
  long seed;  // -1: the file did not load
};

void CheckSeeds(const std::vector<std::uint64_t>& seeds) {
  if (seeds.empty()) throw UsageError("--seeds: expected at least one seed");
  if (seeds.size() > kMaxSeeds) {
    throw UsageError("--seeds: " + std::to_string(seeds.size()) + " seeds; expected at most " +
                     std::to_string(kMaxSeeds) + " (each seed repeats every Table run)");
  }
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (seeds[i] == seeds[j]) {
        throw UsageError("--seeds: the seed " + std::to_string(seeds[i]) +
                         " is given twice (each seed's runs go to their own folder)");
      }
    }
  }
}

// The jobs of a batch with what runs.csv says of each; names unique per output folder.
struct Batch {
  Jobs jobs;
  std::vector<PlannedRun> runs;
  std::map<std::string, std::string> name_to_file;
};

// The run of `job`'s file with `overrides` and without its faults, beside it (in runs.csv as
// job's last row says). Named after the run it mirrors (its scenario name, or the file's stem
// if it failed to load), so that each pair sits side by side in the run folder.
void AddFaultFreeTwin(const Job& job, std::vector<std::string> overrides, const std::string& folder,
                      Batch* batch) {
  const std::string stem = fs::path(job.file).stem().string();
  overrides.push_back("faults=[]");
  overrides.push_back("name=" + (job.scenario ? job.scenario->name : stem) + kFaultFreeSuffix);
  const PlannedRun run = batch->runs.back();
  batch->jobs.push_back(LoadJob(job.file, overrides, job.out_root, &batch->name_to_file));
  Job& twin = *batch->jobs.back();
  twin.video = job.video;
  if (twin.scenario) twin.label = folder + "/" + twin.scenario->name;
  batch->runs.push_back(run);
}

// The runs of one file under its plan entry: per seed (or once), per grid point (or once).
void AddEntryRuns(const PlanEntry& entry, const std::string& file, const std::string& rel,
                  const ReproduceArgs& args, Batch* batch) {
  const bool per_seed = entry.seeds == PlanSeeds::kCommandLine;
  const std::vector<SweepPoint> grid =
      entry.grid.empty() ? std::vector<SweepPoint>(1) : SweepGrid(entry.grid);
  const std::string stem = fs::path(file).stem().string();
  const std::size_t seed_runs = per_seed ? args.seeds.size() : 1;
  for (std::size_t k = 0; k < seed_runs; ++k) {
    std::vector<std::string> overrides = args.overrides;
    if (per_seed) overrides.push_back("seed=" + std::to_string(args.seeds[k]));
    const std::string folder = PlanOutFolder(entry, per_seed ? args.seeds[k] : 0);
    const std::string root = (fs::path(args.out_dir) / folder).string();
    for (const SweepPoint& point : grid) {
      std::vector<std::string> run_overrides = point.Overrides(overrides);
      if (!entry.grid.empty()) run_overrides.push_back("name=" + stem + point.suffix);
      batch->jobs.push_back(LoadJob(file, run_overrides, root, &batch->name_to_file));
      Job& job = *batch->jobs.back();
      job.video = args.video && (entry.video == PlanVideo::kAll ||
                                 (entry.video == PlanVideo::kFirstSeed && k == 0));
      if (job.scenario) job.label = folder + "/" + job.scenario->name;
      const long seed = per_seed       ? static_cast<long>(args.seeds[k])
                        : job.scenario ? static_cast<long>(job.scenario->seed)
                                       : -1;
      batch->runs.push_back({rel, entry.group, seed});
      if (entry.fault_free_twin) AddFaultFreeTwin(job, run_overrides, folder, batch);
    }
  }
}

// A scenario file and the plan entry it runs under.
struct PlannedFile {
  std::string file, rel;
  const PlanEntry* entry;
};

// Every scenario file under the folder, in sorted order, with its entry; the runs counted
// (and bounded) before any is loaded.
std::vector<PlannedFile> MatchFiles(const ReproducePlan& plan,
                                    const std::vector<std::string>& files,
                                    const std::string& scen_dir, std::size_t seeds) {
  std::vector<PlannedFile> matched;
  double runs = 0.0;
  for (const std::string& file : files) {
    const std::string rel = fs::relative(file, scen_dir).generic_string();
    const PlanEntry* entry = plan.Match(rel);
    if (entry == nullptr) {
      std::fprintf(stderr, "mmsim: %s: no entry of %s matches it; not run\n", file.c_str(),
                   plan.path.c_str());
      continue;
    }
    matched.push_back({file, rel, entry});
    runs += static_cast<double>(entry->seeds == PlanSeeds::kCommandLine ? seeds : 1) *
            static_cast<double>(entry->grid.empty() ? 1 : SweepGrid(entry->grid).size()) *
            (entry->fault_free_twin ? 2.0 : 1.0);
  }
  if (matched.empty()) {
    throw UsageError(plan.path + ": no scenario file of " + scen_dir + " matches an entry");
  }
  if (runs > static_cast<double>(kMaxRuns)) {
    throw UsageError(
        Format("%s with %zu seeds makes %.0f runs; expected at most %ld (fewer "
               "--seeds or a smaller grid)",
               plan.path.c_str(), seeds, runs, kMaxRuns));
  }
  return matched;
}

// runs.csv: what ran where, for the report (paths relative to OUT).
void WriteRunsCsv(const Batch& batch, const std::string& out_dir) {
  auto name = [](const Job& job) {
    return job.scenario ? job.scenario->name : fs::path(job.file).stem().string();
  };
  auto run_dir = [out_dir, name](const Job& job) {
    return job.scenario ? fs::relative(fs::path(job.out_root) / name(job), out_dir).generic_string()
                        : "";
  };
  auto if_ok = [](const Job& job, double value) {
    return job.state == JobState::kOk ? CsvNumber(value) : "";
  };
  const std::vector<PlannedRun>& runs = batch.runs;
  ResultsTable(batch.jobs)
      .Column("name", [name](const Job& job, std::size_t) { return CsvQuoted(name(job)); })
      .Column("group", [&runs](const Job&, std::size_t i) { return runs[i].group; })
      .Column("seed", [&runs](const Job&, std::size_t i) { return std::to_string(runs[i].seed); })
      .Column("scenario",
              [&runs](const Job&, std::size_t i) { return CsvQuoted(runs[i].rel_file); })
      .Column("run_dir", [run_dir](const Job& job, std::size_t) { return CsvQuoted(run_dir(job)); })
      .Column("status", [](const Job& job, std::size_t) { return StateName(job.state); })
      .Column("wall_time_s",
              [if_ok](const Job& job, std::size_t) { return if_ok(job, job.summary.wall_time_s); })
      .Column("sim_time_s",
              [if_ok](const Job& job, std::size_t) { return if_ok(job, job.summary.sim_time_s); })
      .Column("video",
              [name, run_dir](const Job& job, std::size_t) -> std::string {
                const bool has_video = job.state == JobState::kOk && job.video &&
                                       fs::exists(fs::path(job.out_root) / name(job) / "video.mp4");
                return has_video ? CsvQuoted(run_dir(job) + "/video.mp4") : "";
              })
      .Column("error", [](const Job& job, std::size_t) { return CsvQuoted(job.error); })
      .Write((fs::path(out_dir) / "runs.csv").string());
}

// The folder of the fault runs' plan, or "" for none: --faults, else the folder "faults" beside
// the scenarios folder when it has a plan (scenarios/faults beside scenarios/paper, installed
// or not); a scenarios folder of one's own has no fault runs unless one puts them beside it.
std::string FaultsDir(const ReproduceArgs& args, const std::string& scen_dir) {
  if (args.no_faults) return "";
  if (!args.faults_dir.empty()) return args.faults_dir;
  fs::path scen = fs::absolute(scen_dir).lexically_normal();
  if (!scen.has_filename()) scen = scen.parent_path();  // "dir/" normalises to "dir/"
  const fs::path sibling = scen.parent_path() / "faults";
  std::error_code ec;
  if (fs::is_regular_file(sibling / kPlanFileName, ec)) return sibling.string();
  std::fprintf(stderr, "mmsim: no fault runs: %s not found (--faults DIR names a folder)\n",
               (sibling / kPlanFileName).string().c_str());
  return "";
}

// The robots' plan beside the scenarios folder (scenarios/robots beside scenarios/paper: the
// paper's experiments on every shipped robot), or "" when there is none.
std::string RobotsDir(const std::string& scen_dir) {
  fs::path scen = fs::absolute(scen_dir).lexically_normal();
  if (!scen.has_filename()) scen = scen.parent_path();
  const fs::path sibling = scen.parent_path() / "robots";
  std::error_code ec;
  return fs::is_regular_file(sibling / kPlanFileName, ec) ? sibling.string() : "";
}

// The runs of the plan of `dir` (its reproduce.yaml over its scenario files) into `batch`.
void AddPlanRuns(const std::string& dir, const ReproduceArgs& args, Batch* batch) {
  const std::vector<std::string> files = FindScenarioFiles(dir, /*recursive=*/true);
  const ReproducePlan plan = LoadReproducePlan((fs::path(dir) / kPlanFileName).string());
  for (const PlannedFile& f : MatchFiles(plan, files, dir, args.seeds.size())) {
    AddEntryRuns(*f.entry, f.file, f.rel, args, batch);
  }
}

int ReproduceCommand(const ReproduceArgs& args, const VideoOptions& video_options) {
  if (args.video) CheckVideoSupport();
  const std::string data = control::DataDir();
  const std::string scen_dir =
      args.scenarios_dir.empty() ? data + "/scenarios/paper" : args.scenarios_dir;
  const std::string report_script = ReportScript(data + "/tools");
  CheckSeeds(args.seeds);
  // A folder without scenarios is reported as such, before its (missing) plan.
  Batch batch;
  AddPlanRuns(scen_dir, args, &batch);
  const std::string faults_dir = FaultsDir(args, scen_dir);
  if (!faults_dir.empty()) AddPlanRuns(faults_dir, args, &batch);
  const std::string robots_dir = RobotsDir(scen_dir);
  if (!robots_dir.empty()) AddPlanRuns(robots_dir, args, &batch);

  if (args.video) CheckCameraOfFirstScenario(video_options.camera, batch.jobs);
  CheckBatchSpace("reproduce", batch.jobs, video_options, args.out_dir);
  const auto start = Clock::now();
  RunPool(batch.jobs, args.jobs, !args.quiet, video_options, args.out_dir);
  const double wall = SecondsSince(start);

  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder '" + args.out_dir + "': " + ec.message());
  }
  WriteRunsCsv(batch, args.out_dir);
  const JobCounts counts = CountJobs(batch.jobs);
  std::printf("%zu runs: %d ok, %d failed, %d bad files%s; %.1f s wall\n", batch.jobs.size(),
              counts.ok, counts.failed, counts.bad_files, InterruptedNote(counts).c_str(), wall);
  if (Interrupted()) {
    // No report from a part of the runs: report.md (if any) is still the last complete one's.
    ReportInterruptedBatch(batch.jobs);
    std::printf("report.md not updated (interrupted); runs.csv lists the finished runs\n");
    return ExitCode(counts);
  }

  ReportInputs report;
  report.python = args.python;
  report.script = report_script;
  report.out_dir = args.out_dir;
  report.scenarios_dir = scen_dir;
  report.wall_s = wall;
  report.jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::thread::hardware_concurrency());
  for (std::uint64_t seed : args.seeds) {
    report.seeds += (report.seeds.empty() ? "" : ",") + std::to_string(seed);
  }
  report.command_line = args.command_line;
  if (!RunReportScript(report)) return kExitRunFailed;
  std::printf("Report: %s\n", (fs::path(args.out_dir) / "report.md").string().c_str());
  return ExitCode(counts);
}

}  // namespace

Subcommand RegisterReproduceCommand(CLI::App& app, const std::string& command_line) {
  auto args = std::make_shared<ReproduceArgs>();
  args->command_line = command_line;
  CLI::App* repro = app.add_subcommand(
      "reproduce",
      "Run the paper's experiments as the scenarios folder's reproduce.yaml plans them (Tables I "
      "and II for each seed, the figures once, the Fig. 10 grid) and the fault folder's plan (each "
      "fault scenario with and without its faults) in parallel, then write OUT/report.md with the "
      "paper's numbers beside ours, plots and videos");
  repro->add_option("--out,-o", args->out_dir, "Output folder")->capture_default_str();
  repro->add_option("--scenarios,--scenarios-dir", args->scenarios_dir,
                    "Folder of the scenarios and their plan, reproduce.yaml (default: the data "
                    "folder's scenarios/paper)");
  CLI::Option* faults = repro->add_option(
      "--faults,--faults-dir", args->faults_dir,
      "Folder of the fault scenarios and their plan, reproduce.yaml: each runs as it "
      "is and without its faults (default: the folder 'faults' beside the scenarios "
      "folder, when it has a reproduce.yaml)");
  repro->add_flag("--no-faults", args->no_faults, "Leave the fault runs out")->excludes(faults);
  repro->add_option("--seeds", args->seeds, "Noise seeds of the Table runs (averaged)")
      ->delimiter(',')
      ->capture_default_str();
  AddJobsOption(repro, &args->jobs);
  AddSetOption(repro, &args->overrides, " (every run)");
  repro->add_flag("--video", args->video,
                  "Also record video.mp4 for the runs the plan says (the paper's: every figure "
                  "run but Fig. 10's, and the first seed's Table runs)");
  args->video_flags.Register(repro, sim::RenderQuality::kStandard);
  repro->add_option("--python", args->python,
                    "Python 3 with matplotlib for tools/report.py (default: $MMSIM_PYTHON, else "
                    "/usr/bin/python3)");
  AddNoProgressFlag(repro, &args->quiet);
  return {repro, [args] { return ReproduceCommand(*args, args->video_flags.Options()); }};
}

}  // namespace mm::cli
