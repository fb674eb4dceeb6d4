#include "batch_outcome.h"

#include <cstdio>

#include "exit_codes.h"
#include "interrupt.h"
#include "progress.h"

namespace mm::cli {

JobCounts CountJobs(const Jobs& jobs) {
  JobCounts c;
  for (const auto& job : jobs) {
    c.ok += job->state == JobState::kOk;
    c.failed += job->state == JobState::kFailed;
    c.bad_files += job->state == JobState::kBadFile;
    c.interrupted += job->state == JobState::kInterrupted;
    c.not_started += job->state == JobState::kPending;
  }
  return c;
}

int ExitCode(const JobCounts& counts) {
  if (Interrupted()) return InterruptExitCode();
  if (counts.failed > 0) return kExitRunFailed;
  if (counts.bad_files > 0) return kExitUsage;
  return kExitOk;
}

std::string InterruptedNote(const JobCounts& counts) {
  if (!Interrupted()) return "";
  return Format("; interrupted by %s: %d stopped, %d not started", StopSignalName(),
                counts.interrupted, counts.not_started);
}

void ReportInterruptedBatch(const Jobs& jobs) {
  const JobCounts c = CountJobs(jobs);
  std::string stopped;
  for (const auto& job : jobs) {
    if (job->state != JobState::kInterrupted) continue;
    stopped += Format("%s%s at t = %.3f s of %g s", stopped.empty() ? "" : ", ",
                      job->Label().c_str(), job->stopped_at_s, job->scenario->duration_s);
  }
  const int finished = c.ok + c.failed;
  std::fprintf(stderr,
               "mmsim: interrupted by %s: %d run%s finished, %d stopped%s, %d not started; "
               "nothing written for those\n",
               StopSignalName(), finished, finished == 1 ? "" : "s", c.interrupted,
               stopped.empty() ? "" : (" (" + stopped + ")").c_str(), c.not_started);
}

}  // namespace mm::cli
