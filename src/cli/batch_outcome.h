// How a batch of runs ended: counts by state, the exit code, and the lines that say what an
// interrupt (SIGINT/SIGTERM) left undone.
#pragma once

#include <string>

#include "job.h"

namespace mm::cli {

struct JobCounts {
  int ok = 0, failed = 0, bad_files = 0, interrupted = 0, not_started = 0;
};
JobCounts CountJobs(const Jobs& jobs);

/// The exit code of a batch: 128 + the signal after SIGINT/SIGTERM, else 1 if any run failed,
/// else 2 if any file was bad, else 0.
int ExitCode(const JobCounts& counts);

/// After SIGINT/SIGTERM "; interrupted by SIGTERM: 1 stopped, 2 not started", for the batch's
/// summary line; "" otherwise.
std::string InterruptedNote(const JobCounts& counts);

/// After an interrupt: one line on stderr, e.g. "mmsim: interrupted by SIGINT: 1 run finished,
/// 1 stopped (b at t = 3.200 s of 10000 s), 1 not started; nothing written for those".
void ReportInterruptedBatch(const Jobs& jobs);

}  // namespace mm::cli
