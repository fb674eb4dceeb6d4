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

/// The one-line summary and the metrics table of a finished run, on stdout.
void PrintSummary(const scenario::RunSummary& r);

/// kPending after the pool returns: not started because of an interrupt. kInterrupted: stopped
/// by SIGINT/SIGTERM while running; it wrote nothing.
enum class JobState { kPending, kRunning, kOk, kBadFile, kFailed, kInterrupted };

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
  double stopped_at_s = 0.0;          // simulated time reached when interrupted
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
  int ok = 0, failed = 0, bad_files = 0, interrupted = 0, not_started = 0;
};
JobCounts CountJobs(const std::vector<std::unique_ptr<Job>>& jobs);
/// The exit code of a batch: 128 + the signal after SIGINT/SIGTERM, else 1 if any run failed,
/// else 2 if any file was bad, else 0.
int ExitCode(const JobCounts& counts);

/// After SIGINT/SIGTERM "; interrupted by SIGTERM: 1 stopped, 2 not started", for the batch's
/// summary line; "" otherwise.
std::string InterruptedNote(const JobCounts& counts);

/// Whether a job belongs in a summary CSV: every job unless an interrupt stopped it or kept it
/// from starting (the CSVs of an interrupted batch cover the runs that finished).
bool Finished(const Job& job);

/// After an interrupt: one line on stderr, e.g. "mmsim: interrupted by SIGINT: 1 run finished,
/// 1 stopped (b at t = 3.200 s of 10000 s), 1 not started; nothing written for those".
void ReportInterruptedBatch(const std::vector<std::unique_ptr<Job>>& jobs);

/// Exit 2 before any run when the outputs of all loaded jobs (videos included, for the jobs
/// that record one) will not fit in `out_dir`'s file system; see CheckOutputSpace.
void CheckBatchSpace(const std::string& what, const std::vector<std::unique_ptr<Job>>& jobs,
                     const VideoOptions& video_options, const std::string& out_dir);

/// suite_summary.csv: one row per finished scenario, every metric any run produced (blank if
/// absent).
void WriteSuiteCsv(const std::string& path, const std::vector<std::unique_ptr<Job>>& jobs);

/// Loads `file` into a new job (a bad file is reported at once and marked kBadFile). Names
/// must be unique within one out_root (each run needs its own folder).
std::unique_ptr<Job> LoadJob(const std::string& file, const std::vector<std::string>& overrides,
                             const std::string& out_root,
                             std::map<std::string, std::string>* name_to_file);

/// Runs the loaded jobs on `jobs_wanted` threads (0: the hardware's). The main thread prints
/// one line per finished run and redraws the status line. Each run is built in a hidden folder
/// and renamed into place (run_dir.h). After SIGINT/SIGTERM no job starts, the running ones
/// stop at the end of their tick and leave nothing, and RunPool returns once they have.
void RunPool(const std::vector<std::unique_ptr<Job>>& jobs, int jobs_wanted, bool progress,
             const VideoOptions& video_options, const std::string& out_dir);

/// An unknown --camera is a UsageError (exit 2), found before anything is written.
void CheckCameraOrThrowUsage(const std::string& camera, const scenario::Scenario& s);
/// The same for the first scenario that loaded: every run shares the robot's MJCF, whose
/// cameras are the choices; the scene adds none.
void CheckCameraOfFirstScenario(const std::string& camera,
                                const std::vector<std::unique_ptr<Job>>& jobs);

}  // namespace mm::cli
