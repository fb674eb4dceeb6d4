#include "video_flags.h"

#include <CLI/CLI.hpp>
#include <stdexcept>

#include "exit_codes.h"

namespace mm::cli {

namespace {

std::string QualityChoices() {
  std::string out;
  for (const std::string& n : sim::RenderQualityNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

void VideoFlags::Register(CLI::App* app, sim::RenderQuality default_quality) {
  quality_ = sim::RenderQualityName(default_quality);
  app->add_option("--fps", fps_, "Video frames per second (the video clock)")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  // Checked in Options(), as --size is: one message naming the flag and the choices.
  app->add_option("--quality", quality_,
                  "Video quality: draft (640x480, no shadows, no anti-aliasing), standard "
                  "(960x540, no shadows, no anti-aliasing), high (1280x720, shadows, 4x "
                  "anti-aliasing)")
      ->capture_default_str();
  app->add_option("--size", size_,
                  "Video size WIDTHxHEIGHT (even numbers; default: the --quality's)");
  app->add_option("--camera", camera_,
                  "Video camera: fixed (overview), follow (moves with the base), top (from "
                  "above), or a camera of the MJCF (side, overview)")
      ->capture_default_str();
}

VideoOptions VideoFlags::Options() const {
  VideoOptions v;
  v.fps = fps_;
  v.camera = camera_;
  sim::RenderQuality quality;
  try {
    quality = sim::ParseRenderQuality(quality_);
  } catch (const std::invalid_argument&) {
    throw UsageError("--quality " + quality_ + ": expected one of " + QualityChoices());
  }
  const sim::RendererConfig look = sim::RendererConfigFor(quality);
  v.quality = quality_;
  v.width = look.width;
  v.height = look.height;
  v.samples = look.samples;
  v.shadows = look.shadows;
  v.shadow_size = look.shadow_size;
  if (!size_.empty()) {
    try {
      ParseSize(size_, &v.width, &v.height);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return v;
}

void CheckCameraOrThrowUsage(const std::string& camera, const scenario::Scenario& s) {
  try {
    CheckCamera(camera, s);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--camera: ") + e.what());
  }
}

}  // namespace mm::cli
