// `--video`: a RunObserver that renders the run off-screen on the video clock (frame k shows
// the state at the control tick nearest to t = k / fps) and encodes it to an MP4 with ffmpeg.
// It only reads the run (const views, its own copy of mjData), so the CSVs do not change.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "mm/scenario/experiment/runner.h"
#include "view/tick_overlay.h"

namespace mm::sim {
class Renderer;
class VideoWriter;
}  // namespace mm::sim

namespace mm::cli {

struct VideoOptions {
  std::string path;  ///< output .mp4; empty: no video
  double fps = 30.0;
  int width = 1280;
  int height = 720;
  std::string camera = "follow";  ///< a preset (fixed, follow, top) or an MJCF camera name
  // The renderer's look (sim::RendererConfig), as --quality sets it; the defaults are "high".
  std::string quality = "high";
  int samples = 4;  ///< multisampling, 0: none
  bool shadows = true;
  int shadow_size = 2048;
  int encoder_threads = 0;  ///< x264 threads (sim::VideoConfig::threads), 0: ffmpeg's choice
};

/// "draft: no shadows, no anti-aliasing", "high: shadows, 4x anti-aliasing": what the output
/// lines say of a video's look.
std::string DescribeLook(const VideoOptions& options);

/// Parses "WIDTHxHEIGHT" (e.g. "1280x720"); throws std::invalid_argument.
void ParseSize(const std::string& text, int* width, int* height);

/// Throws std::runtime_error if videos cannot be made here (no OSMesa in this build, no
/// ffmpeg on PATH), so that a long run does not fail at its start.
void CheckVideoSupport();

/// Throws std::invalid_argument naming the choices if `camera` is neither a preset nor a
/// camera of the scenario's MJCF model. Called before a run writes anything, so that a typo
/// costs neither a half-made output folder nor a run.
void CheckCamera(const std::string& camera, const scenario::Scenario& scenario);

class VideoObserver : public scenario::RunObserver {
 public:
  explicit VideoObserver(VideoOptions options);
  ~VideoObserver() override;

  void OnStart(const scenario::Scenario& scenario, const sim::World& world) override;
  void OnTick(const scenario::TickView& view) override;
  void OnFinish() override;

  long frames() const { return frames_; }
  double render_seconds() const { return render_s_; }  ///< wall time in Renderer::Render
  double encode_seconds() const { return encode_s_; }  ///< wall time handing frames to ffmpeg
  const VideoOptions& options() const { return options_; }

 private:
  void RenderFrame(double t);

  VideoOptions options_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<sim::VideoWriter> writer_;
  const sim::World* world_ = nullptr;
  std::string name_;
  double dt_ = 0.008;
  long total_frames_ = 0, frames_ = 0;
  double render_s_ = 0.0, encode_s_ = 0.0;
  // What the overlay shows, updated every tick.
  std::vector<Eigen::Vector3d> desired_path_, ee_trail_, base_trail_;
  Eigen::Vector3d bounds_lo_, bounds_hi_;
  view::TickOverlay tick_;
};

}  // namespace mm::cli
