// What is checked of a loaded batch before any of its runs starts, so that a mistake costs
// neither a run nor a half-made output folder.
#pragma once

#include <string>

#include "job.h"
#include "video_observer.h"

namespace mm::cli {

/// Exit 2 (UsageError) when the outputs of all loaded jobs (videos included, for the jobs that
/// record one) will not fit in `out_dir`'s file system; see CheckOutputSpace.
void CheckBatchSpace(const std::string& what, const Jobs& jobs, const VideoOptions& video_options,
                     const std::string& out_dir);

/// An unknown --camera is a UsageError, found on the first scenario that loaded: every run
/// shares the robot's MJCF, whose cameras are the choices; the scene adds none.
void CheckCameraOfFirstScenario(const std::string& camera, const Jobs& jobs);

}  // namespace mm::cli
