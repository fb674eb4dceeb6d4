// One scenario run of a batch (suite, sweep, reproduce): its file, where it goes, its state as
// the pool runs it, and its result.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::cli {

/// kPending after the pool returns: not started because of an interrupt. kInterrupted: stopped
/// by SIGINT/SIGTERM while running; it wrote nothing.
enum class JobState { kPending, kRunning, kOk, kBadFile, kFailed, kInterrupted };

/// "ok", "FAILED", "bad file", ...: the status column of the tables.
const char* StateName(JobState s);

/// Workers write only their own Job; the main thread reads the atomics while they run.
struct Job {
  std::string file;
  std::string out_root;  ///< the run goes to out_root/<name>/
  std::string label;     ///< how progress lines name it ("" : the scenario's name)
  bool video = false;    ///< record out_root/<name>/video.mp4
  std::optional<scenario::Scenario> scenario;
  std::string error;  ///< load or run failure, one line
  scenario::RunSummary summary;
  std::atomic<JobState> state{JobState::kPending};
  std::atomic<double> progress{0.0};  ///< fraction of the duration simulated
  bool reported = false;              ///< its result line was printed (main thread only)
  double stopped_at_s = 0.0;          ///< simulated time reached when interrupted
  long video_frames = 0;
  double video_render_s = 0.0;
  /// Optional: called in the worker once the run has written its files into `dir` (the
  /// hidden folder) and before it is renamed into place, e.g. to add a study's manifest.json.
  std::function<void(const Job& job, const std::string& dir)> before_commit;
  const std::string& Label() const { return label.empty() ? scenario->name : label; }
};

using Jobs = std::vector<std::unique_ptr<Job>>;

/// Whether a job belongs in a summary CSV: every job unless an interrupt stopped it or kept it
/// from starting (the CSVs of an interrupted batch cover the runs that finished).
bool Finished(const Job& job);

/// Loads `file` into a new job (a bad file is reported on stderr at once and marked kBadFile).
/// Names must be unique within one out_root (each run needs its own folder): `name_to_file`
/// holds the names taken so far.
std::unique_ptr<Job> LoadJob(const std::string& file, const std::vector<std::string>& overrides,
                             const std::string& out_root,
                             std::map<std::string, std::string>* name_to_file);

}  // namespace mm::cli
