// Before anything runs: will the outputs fit on the disk? The estimate (mm::scenario's
// EstimateOutputBytes, plus the video here) against the free space of the output folder.
#pragma once

#include <cstdint>
#include <string>

#include "mm/scenario/output/output_estimate.h"
#include "mm/scenario/scenario.h"
#include "video_observer.h"

namespace mm::cli {

/// A run's video may have at most this many frames (--fps x duration_s): 1e6 frames are 9.3 h
/// at 30 fps and, at ~10 ms to render and encode one at 640x360, about 3 h of work.
constexpr long kMaxVideoFrames = 1000000;

/// The frames of a video of `duration_s` at `fps` (the VideoObserver's count). Throws
/// UsageError naming --fps and the bound above kMaxVideoFrames.
long VideoFrames(double duration_s, double fps, const std::string& scenario_name);

/// An upper bound of the MP4's bytes: frames x (0.2 bit x width x height + 200 bytes), plus
/// 64 kB of container. See output_space.cc for the measurements behind the bound.
std::uint64_t VideoBytesBound(long frames, int width, int height);

/// The bytes a run of `s` writes into its folder, its video included when `video` is set.
std::uint64_t RunBytesBound(const scenario::Scenario& s, const VideoOptions* video);

/// Free bytes where `out_dir` is or will be (its nearest existing parent). The environment
/// variable MMSIM_TEST_FREE_BYTES, when set, replaces the file system's number: the tests use
/// it to check the refusal without filling a disk (a small file system needs root to mount).
std::uint64_t FreeBytes(const std::string& out_dir);

/// Throws UsageError (exit 2) when `need` bytes exceed the free space of `out_dir`, with both
/// numbers and what to change; prints the estimate on stderr when it exceeds 1 GB. `what`
/// names the run(s): "fig8_slalom", "suite (5 runs)".
void CheckOutputSpace(const std::string& what, std::uint64_t need, const std::string& out_dir);

}  // namespace mm::cli
