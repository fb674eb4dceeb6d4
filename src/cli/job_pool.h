// The pool that suite, sweep and reproduce run their jobs in: worker threads that each run one
// job at a time, and the main thread, which owns the terminal.
#pragma once

#include <string>

#include "job.h"
#include "video_observer.h"

namespace mm::cli {

/// Runs the loaded (kPending) jobs on `jobs_wanted` threads (0: the hardware's). The main
/// thread prints one line per finished run and redraws the status line. Each run is built in a
/// hidden folder and renamed into place (run_dir.h). After SIGINT/SIGTERM no job starts, the
/// running ones stop at the end of their tick and leave nothing, and RunPool returns once they
/// have. `out_dir` is only named in the first line.
void RunPool(const Jobs& jobs, int jobs_wanted, bool progress, const VideoOptions& video_options,
             const std::string& out_dir);

}  // namespace mm::cli
