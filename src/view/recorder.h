// `mmsim view --record FILE.mp4`: what the window shows, on the wall clock, through the
// videos' encoder (sim::VideoWriter, ffmpeg). The window draws only when something changed,
// so a frame stays on screen until the next one: the recorder repeats the last frame for the
// video's frames in between (a paused stretch is a still in the video, as on the screen).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mm::sim {
class VideoWriter;
}  // namespace mm::sim

namespace mm::view {

class Recorder {
 public:
  static constexpr double kFps = 30.0;

  /// Starts ffmpeg (throws std::runtime_error if there is none, std::invalid_argument for a
  /// bad size).
  Recorder(const std::string& path, int width, int height);
  ~Recorder();

  /// The picture the window shows from now on (RGB rows top-down, the window's size).
  void Show(const std::uint8_t* rgb);
  /// Holds the last picture up to now and finishes the file; idempotent.
  void Close();
  long frames() const;
  const std::string& path() const { return path_; }

 private:
  void CatchUp();  // the last picture for the video frames due before now

  std::string path_;
  std::unique_ptr<sim::VideoWriter> writer_;
  std::vector<std::uint8_t> last_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  long written_ = 0;
  bool closed_ = false;
};

}  // namespace mm::view
