#include "video_flags.h"

#include <CLI/CLI.hpp>
#include <stdexcept>

#include "exit_codes.h"

namespace mm::cli {

void VideoFlags::Register(CLI::App* app, const std::string& default_size) {
  size_ = default_size;
  app->add_option("--fps", fps_, "Video frames per second (the video clock)")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  app->add_option("--size", size_, "Video size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  app->add_option("--camera", camera_,
                  "Video camera: fixed (overview), follow (moves with the base), top (from "
                  "above), or a camera of the MJCF (side, overview)")
      ->capture_default_str();
}

VideoOptions VideoFlags::Options() const {
  VideoOptions v;
  v.fps = fps_;
  v.camera = camera_;
  try {
    ParseSize(size_, &v.width, &v.height);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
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
