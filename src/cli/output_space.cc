#include "output_space.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "exit_codes.h"
#include "progress.h"

namespace mm::cli {
namespace {

namespace fs = std::filesystem;

// x264 at the encoder's settings (CRF 23, preset veryfast, yuv420p; src/sim/video.cc) spends
// little on the rendered scenes. Measured over 10 s of the paper's runs: 0.008-0.028 bits per
// pixel and frame at 640x360 and 1280x720 (fixed and follow cameras, fig8_slalom), up to 0.055
// at 320x240 (fig9 with the follow camera). The bound takes 0.2, 3.6x the worst of those, for
// busier views, plus per-frame headers and the MP4's sample tables, and the container itself.
// An encoder has no hard upper bound short of raw frames (24 bpp); this one is stated, not
// proven, and the CSVs (which do have a hard bound) are most of the bytes.
constexpr double kVideoBitsPerPixel = 0.2;
constexpr std::uint64_t kVideoFrameOverheadBytes = 200;
constexpr std::uint64_t kVideoContainerBytes = 64 * 1024;

constexpr std::uint64_t kNoticeBytes = 1000000000;  // 1 GB: print the estimate above this

}  // namespace

long VideoFrames(double duration_s, double fps, const std::string& scenario_name) {
  const double frames = std::ceil(duration_s * fps - 1e-9);
  if (!(frames <= static_cast<double>(kMaxVideoFrames))) {
    throw UsageError(
        Format("%s: --fps %g x duration_s %g s = %.4g video frames; expected at "
               "most %ld (lower --fps or duration_s, or leave out --video)",
               scenario_name.c_str(), fps, duration_s, frames, kMaxVideoFrames));
  }
  return static_cast<long>(frames);
}

std::uint64_t VideoBytesBound(long frames, int width, int height) {
  const double per_frame = kVideoBitsPerPixel * width * height / 8.0;
  return kVideoContainerBytes +
         static_cast<std::uint64_t>(std::ceil(frames * (per_frame + kVideoFrameOverheadBytes)));
}

std::uint64_t RunBytesBound(const scenario::Scenario& s, const VideoOptions* video) {
  std::uint64_t bytes = scenario::EstimateOutputBytes(s).Total();
  if (video != nullptr) {
    bytes +=
        VideoBytesBound(VideoFrames(s.duration_s, video->fps, s.name), video->width, video->height);
  }
  return bytes;
}

std::uint64_t FreeBytes(const std::string& out_dir) {
  if (const char* env = std::getenv("MMSIM_TEST_FREE_BYTES"); env != nullptr && *env != '\0') {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(env, &end);
    if (end == env || *end != '\0' || errno != 0 || !(v >= 0)) {
      throw UsageError(std::string("MMSIM_TEST_FREE_BYTES=") + env +
                       ": expected a number of bytes >= 0");
    }
    return static_cast<std::uint64_t>(std::min(v, 1.8e19));
  }
  fs::path p = fs::absolute(out_dir);
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
  const fs::space_info info = fs::space(p, ec);
  if (ec) return UINT64_MAX;  // unknown: do not refuse a run for it
  return info.available;
}

void CheckOutputSpace(const std::string& what, std::uint64_t need, const std::string& out_dir) {
  const std::uint64_t free = FreeBytes(out_dir);
  if (need > free) {
    throw UsageError(what + ": the outputs need about " + scenario::FormatBytes(need) +
                     " but only " + scenario::FormatBytes(free) + " are free in '" + out_dir +
                     "'; lower duration_s, raise outputs.timeseries_every or set "
                     "outputs.timeseries=false");
  }
  if (need > kNoticeBytes) {
    std::fprintf(stderr, "mmsim: %s: the outputs will take up to %s in '%s' (%s free)\n",
                 what.c_str(), scenario::FormatBytes(need).c_str(), out_dir.c_str(),
                 free == UINT64_MAX ? "unknown" : scenario::FormatBytes(free).c_str());
  }
}

}  // namespace mm::cli
