// What the subcommands share: run folders and summaries, CSV quoting, and the pool of jobs
// that suite, sweep and reproduce run in parallel (internal to the mmsim executable).
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mm/scenario/csv.h"
#include "mm/scenario/runner.h"
#include "mm/scenario/scenario.h"
#include "video_observer.h"

namespace mm::cli {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start);

/// "412x" (sim time over wall time), or "-" when either is zero.
std::string RealTimeFactor(double sim_s, double wall_s);

/// Creates OUT/<name>/ and writes the effective scenario there before the run, so even a run
/// that fails leaves the exact input that produced it. Returns the folder.
std::string PrepareRunDir(const std::string& out_dir, const scenario::Scenario& s);

/// The one-line summary and the metrics table of a finished run, on stdout.
void PrintSummary(const scenario::RunSummary& r);

enum class JobState { kPending, kRunning, kOk, kBadFile, kFailed };

/// One scenario run of a suite, sweep or reproduce. Workers write only their own Job.
struct Job {
  std::string file;
  std::string out_root;  // the run goes to out_root/<name>/
  std::string label;     // how progress lines name it ("" : the scenario's name)
  bool video = false;    // record out_root/<name>/video.mp4
  std::optional<scenario::Scenario> scenario;
  std::string error;  // load or run failure, one line
  scenario::RunSummary summary;
  std::atomic<JobState> state{JobState::kPending};
  std::atomic<double> progress{0.0};  // fraction of the duration simulated
  bool reported = false;              // its result line was printed (main thread only)
  long video_frames = 0;
  double video_render_s = 0.0;
  const std::string& Label() const { return label.empty() ? scenario->name : label; }
};

/// The *.yaml files of `dir` (and below it if `recursive`), sorted. Throws ScenarioError if
/// `dir` is not a folder or holds none.
std::vector<std::string> FindScenarioFiles(const std::string& dir, bool recursive);

/// The metrics shown in the suite table: the paper's headline numbers when present.
std::vector<std::string> KeyMetrics(const std::vector<std::unique_ptr<Job>>& jobs);

std::optional<double> FindMetric(const scenario::Metrics& metrics, const std::string& name);

const char* StateName(JobState s);

struct JobCounts {
  int ok = 0, failed = 0, bad_files = 0;
};
JobCounts CountJobs(const std::vector<std::unique_ptr<Job>>& jobs);
/// The exit code of a batch: 1 if any run failed, else 2 if any file was bad, else 0.
int ExitCode(const JobCounts& counts);

/// suite_summary.csv: one row per scenario, every metric any run produced (blank if absent).
void WriteSuiteCsv(const std::string& path, const std::vector<std::unique_ptr<Job>>& jobs);

/// Loads `file` into a new job (a bad file is reported at once and marked kBadFile). Names
/// must be unique within one out_root (each run needs its own folder).
std::unique_ptr<Job> LoadJob(const std::string& file, const std::vector<std::string>& overrides,
                             const std::string& out_root,
                             std::map<std::string, std::string>* name_to_file);

/// Runs the loaded jobs on `jobs_wanted` threads (0: the hardware's). The main thread prints
/// one line per finished run and redraws the status line.
void RunPool(const std::vector<std::unique_ptr<Job>>& jobs, int jobs_wanted, bool progress,
             const VideoOptions& video_options, const std::string& out_dir);

/// An unknown --camera is a UsageError (exit 2), found before anything is written.
void CheckCameraOrThrowUsage(const std::string& camera, const scenario::Scenario& s);
/// The same for the first scenario that loaded: every run shares the robot's MJCF, whose
/// cameras are the choices; the scene adds none.
void CheckCameraOfFirstScenario(const std::string& camera,
                                const std::vector<std::unique_ptr<Job>>& jobs);

}  // namespace mm::cli
