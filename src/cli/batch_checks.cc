#include "batch_checks.h"

#include <cstdint>

#include "output_space.h"
#include "progress.h"
#include "video_flags.h"

namespace mm::cli {

void CheckBatchSpace(const std::string& what, const Jobs& jobs, const VideoOptions& video_options,
                     const std::string& out_dir) {
  std::uint64_t need = 0;
  int runs = 0;
  for (const auto& job : jobs) {
    if (!job->scenario) continue;
    need += RunBytesBound(*job->scenario, job->video ? &video_options : nullptr);
    ++runs;
  }
  if (runs > 0) CheckOutputSpace(Format("%s (%d runs)", what.c_str(), runs), need, out_dir);
}

void CheckCameraOfFirstScenario(const std::string& camera, const Jobs& jobs) {
  for (const auto& job : jobs) {
    if (job->scenario) return CheckCameraOrThrowUsage(camera, *job->scenario);
  }
}

}  // namespace mm::cli
