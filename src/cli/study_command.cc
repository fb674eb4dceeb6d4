// mmsim study run | merge | replay: randomized studies (mm/scenario/study.h), sharded across
// processes or a cluster's array jobs (study_folder.h for the folder, study_merge.h for the
// table, study_manifest.h for --resume).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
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
#include "mm/scenario/study/study.h"
#include "progress.h"
#include "study_folder.h"
#include "study_manifest.h"
#include "study_merge.h"
#include "wall_clock.h"

namespace mm::cli {
namespace {

namespace fs = std::filesystem;

struct Shard {
  int k = 0, n = 1;
};

// "K/N" with 0 <= K < N: the trials i with i % N == K.
Shard ParseShard(const std::string& text) {
  Shard s;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.k, &slash, &s.n, &extra) != 3 || slash != '/' ||
      s.n < 1 || s.n > 1000000 || s.k < 0 || s.k >= s.n) {
    throw UsageError("study run: --shard expects K/N with 0 <= K < N (e.g. 0/4 .. 3/4), found '" +
                     text + "'");
  }
  return s;
}

struct RunArgs {
  std::string file, out_dir = "results", shard = "0/1";
  int trials = 0;  // 0: the file's
  bool resume = false, quiet = false;
  int jobs = 0;
  std::vector<std::string> overrides;
};

// A complete earlier run of this very trial: same scenario, same build, outputs intact.
bool AlreadyDone(const std::string& dir, const TrialManifest& expected) {
  const auto m = ReadManifest(dir);
  return m && m->status == "ok" && m->scenario_hash == expected.scenario_hash &&
         m->mmsim_version == expected.mmsim_version && m->git_commit == expected.git_commit &&
         m->mujoco_version == expected.mujoco_version &&
         FileHash(dir + "/metrics.csv") == m->metrics_hash;
}

// A trial that could not be run or failed: its folder keeps scenario.yaml (if any) and
// error.txt (run_dir.h) and gets a manifest saying so, for merge and --resume.
void RecordFailure(const std::string& dir, TrialManifest m, const std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  m.status = "failed";
  m.error = error;
  try {
    WriteManifest(dir, m);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mmsim: %s\n", e.what());
  }
}

int StudyRun(const RunArgs& args) {
  const Shard shard = ParseShard(args.shard);
  scenario::Study study = scenario::LoadStudyFile(args.file, args.overrides);
  if (args.trials > 0) study.trials = args.trials;
  const std::string study_dir = StudyDir(args.out_dir, study);
  ClaimStudyDir(study_dir, StudyRecord(study));
  const TrialManifest build = ThisBuildManifest();

  Jobs jobs;
  std::vector<TrialManifest> manifests;
  int resumed = 0;
  for (int i = shard.k; i < study.trials; i += shard.n) {
    const scenario::TrialDraw draw = scenario::DrawTrial(study, i);
    TrialManifest m = build;
    m.trial = i;
    m.name = scenario::TrialName(study, i);
    m.seed = draw.seed;
    m.values = draw.values;
    const std::string dir = (fs::path(TrialsDir(study_dir)) / m.name).string();
    auto job = std::make_unique<Job>();
    job->file = study.scenario_file;
    job->out_root = TrialsDir(study_dir);
    job->label = m.name;
    try {
      job->scenario = scenario::TrialScenario(study, draw);
      m.scenario_hash = Fnv1a64Hex(scenario::ToYaml(*job->scenario));
    } catch (const scenario::ScenarioError& e) {
      // A draw the schema refuses: the study's own error, reported and recorded per trial.
      job->error = study.source + ": trial " + std::to_string(i) + ": " + e.what();
      job->state = JobState::kBadFile;
      std::fprintf(stderr, "%s\n", job->error.c_str());
      RecordFailure(dir, m, job->error);
    }
    if (job->state == JobState::kPending && args.resume && AlreadyDone(dir, m)) {
      ++resumed;
      continue;
    }
    job->before_commit = [m](const Job& done, const std::string& temp_dir) {
      TrialManifest final = m;
      final.status = "ok";
      final.wall_time_s = done.summary.wall_time_s;
      final.metrics_hash = FileHash(temp_dir + "/metrics.csv");
      WriteManifest(temp_dir, final);
    };
    manifests.push_back(m);
    jobs.push_back(std::move(job));
  }
  CheckBatchSpace("study " + study.name, jobs, VideoOptions{}, args.out_dir);
  const auto start = Clock::now();
  std::printf("Study %s: shard %d/%d, %d of %d trials here%s\n", study.name.c_str(), shard.k,
              shard.n, static_cast<int>(jobs.size()) + resumed, study.trials,
              resumed ? Format(", %d already done (--resume)", resumed).c_str() : "");
  RunPool(jobs, args.jobs, !args.quiet, VideoOptions{}, study_dir);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (jobs[j]->state == JobState::kFailed) {
      RecordFailure((fs::path(TrialsDir(study_dir)) / manifests[j].name).string(), manifests[j],
                    jobs[j]->error);
    }
  }
  const JobCounts counts = CountJobs(jobs);
  const double wall = SecondsSince(start);
  std::printf("Shard %d/%d of %s: %d ok, %d failed, %d bad, %d resumed%s; %.1f s wall, %.2f "
              "trials/s\n",
              shard.k, shard.n, study.name.c_str(), counts.ok, counts.failed, counts.bad_files,
              resumed, InterruptedNote(counts).c_str(), wall,
              wall > 0 ? (counts.ok + counts.failed) / wall : 0.0);
  if (Interrupted()) {
    ReportInterruptedBatch(jobs);
    return ExitCode(counts);
  }
  if (shard.n == 1) {
    const MergeCounts merged = MergeStudy({study_dir}, "", false);
    if (merged.ok != merged.trials && counts.failed == 0 && counts.bad_files == 0) {
      return kExitRunFailed;  // e.g. a resumed trial's folder went missing meanwhile
    }
  }
  return ExitCode(counts);
}

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out_dir;
  bool quiet = false;
};

int StudyMerge(const MergeArgs& args) {
  const MergeCounts c = MergeStudy(args.dirs, args.out_dir, args.quiet);
  return c.ok == c.trials ? kExitOk : kExitRunFailed;
}

struct ReplayArgs {
  std::string file, out_dir = ".";
  int trial = 0;
  std::vector<std::string> overrides;
  bool view = false;  // then open it in `mmsim view`
};

int StudyReplay(const ReplayArgs& args) {
  const scenario::Study study = scenario::LoadStudyFile(args.file, args.overrides);
  if (args.trial < 0 || args.trial >= study.trials) {
    throw UsageError("study replay: --trial must be in [0, " + std::to_string(study.trials - 1) +
                     "] for " + args.file + ", found " + std::to_string(args.trial));
  }
  scenario::TrialDraw draw = scenario::DrawTrial(study, args.trial);
  // The replay records the time series too: outputs never change a run's metrics.
  draw.overrides.push_back("outputs.timeseries=true");
  const scenario::Scenario s = scenario::TrialScenario(study, draw);
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  const std::string path = (fs::path(args.out_dir) / (s.name + ".yaml")).string();
  scenario::WriteFileAtomically(path, scenario::ToYaml(s));
  std::printf("Trial %d of %s (seed %llu): %s\nRun it with: mmsim run %s\n", args.trial,
              study.name.c_str(), static_cast<unsigned long long>(draw.seed), path.c_str(),
              path.c_str());
  std::fflush(stdout);
  return args.view ? ViewScenarioFile(path) : kExitOk;
}

}  // namespace

Subcommand RegisterStudyCommand(CLI::App& app) {
  CLI::App* study = app.add_subcommand(
      "study", "Randomized studies: trials drawn from a study file, sharded, resumed and merged");
  study->require_subcommand(1);

  auto run_args = std::make_shared<RunArgs>();
  CLI::App* run = study->add_subcommand("run", "Run a study's trials (all, or one shard)");
  run->add_option("FILE", run_args->file, "Study YAML file")->required();
  run->add_option("--out,-o", run_args->out_dir, "Output folder; the study goes to OUT/<study>/")
      ->capture_default_str();
  run->add_option("--shard", run_args->shard,
                  "K/N: run only the trials i with i % N == K (0 <= K < N); with N > 1 the "
                  "tables wait for `mmsim study merge`")
      ->capture_default_str();
  run->add_option("--trials", run_args->trials,
                  "Run the first N trials instead of the file's count (every shard and the "
                  "merge must agree: it is part of study.json)")
      ->check(CLI::Range(1, 10000000));
  run->add_flag("--resume", run_args->resume,
                "Skip trials already complete in OUT (same scenario, same build, intact outputs)");
  AddJobsOption(run, &run_args->jobs);
  AddSetOption(run, &run_args->overrides, " (every trial, after the study's set:)");
  AddNoProgressFlag(run, &run_args->quiet);

  auto merge_args = std::make_shared<MergeArgs>();
  CLI::App* merge = study->add_subcommand(
      "merge", "Merge the trials of shards' folders into trials.csv and summary.csv");
  merge->add_option("DIR", merge_args->dirs, "Study folders (OUT/<study>) or OUTs holding one")
      ->required();
  merge->add_option("--out,-o", merge_args->out_dir,
                    "Write the tables to OUT/<study>/ (default: the first folder)");
  merge->add_flag("--quiet,-q", merge_args->quiet, "Do not print the summary");

  auto replay_args = std::make_shared<ReplayArgs>();
  CLI::App* replay = study->add_subcommand(
      "replay", "Write one trial's effective scenario, to run it alone with `mmsim run`");
  replay->add_option("FILE", replay_args->file, "Study YAML file")->required();
  replay->add_option("--trial,-t", replay_args->trial, "Trial index (0-based)")->required();
  replay->add_option("--out,-o", replay_args->out_dir, "Folder for <study>_<trial>.yaml")
      ->capture_default_str();
  AddSetOption(replay, &replay_args->overrides, " (as given to study run)");
  replay->add_flag("--view", replay_args->view,
                   "Then watch the trial in `mmsim view` (needs a display, docs/viewer.md)");

  return {study, [run, merge, run_args, merge_args, replay_args] {
            if (*run) return StudyRun(*run_args);
            if (*merge) return StudyMerge(*merge_args);
            return StudyReplay(*replay_args);
          }};
}

}  // namespace mm::cli
