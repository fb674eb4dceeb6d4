// H.264 MP4 encoding by piping raw RGB frames into an `ffmpeg` child process.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace mm::sim {

/// The full path of executable `name` found on $PATH (or `name` itself if it contains a '/'
/// and is executable); "" if there is none.
std::string FindExecutable(const std::string& name);

struct VideoConfig {
  std::string path;               ///< output .mp4
  int width = 640;                ///< pixels, even
  int height = 480;               ///< pixels, even
  double fps = 30.0;              ///< frames per second of the video clock, (0, 240]
  int crf = 23;                   ///< x264 quality (0 best .. 51 worst)
  /// x264's threads, 0..64; 0 lets ffmpeg choose (about 1.5 a core: too many when several
  /// videos are encoded at once, see render_quality.h ThreadsPerRender)
  int threads = 0;
  std::string ffmpeg = "ffmpeg";  ///< executable, looked up on $PATH
};

/// Starts ffmpeg at construction and feeds it one frame per AddFrame. The MP4 is written to
/// a temporary name next to `path` and renamed when Close() succeeds, so `path` is either a
/// complete video or absent. Not copyable; not thread-safe.
class VideoWriter {
 public:
  /// Throws std::invalid_argument for a bad config and std::runtime_error if ffmpeg is not
  /// found ("ffmpeg not found on PATH; install it, e.g. apt-get install ffmpeg") or cannot be
  /// started.
  explicit VideoWriter(const VideoConfig& config);
  /// Without Close(): stops ffmpeg and removes the temporary file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// One frame, RGB, 3 bytes a pixel, rows top-down, width x height. Throws
  /// std::runtime_error (with ffmpeg's message) if ffmpeg has stopped.
  void AddFrame(const std::uint8_t* rgb);
  /// Finishes the file: waits for ffmpeg and renames the output into place. Throws
  /// std::runtime_error with ffmpeg's messages if it failed. Idempotent.
  void Close();

  long frames() const { return frames_; }
  const VideoConfig& config() const { return config_; }

 private:
  void Abort();
  std::string FfmpegLog() const;

  VideoConfig config_;
  std::string tmp_path_, log_path_;
  pid_t pid_ = -1;
  int fd_ = -1;  // write end of ffmpeg's stdin
  long frames_ = 0;
  bool closed_ = false;
};

}  // namespace mm::sim
