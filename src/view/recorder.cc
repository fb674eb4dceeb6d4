#include "view/recorder.h"

#include <cmath>
#include <cstring>

#include "mm/sim/video.h"

namespace mm::view {

Recorder::Recorder(const std::string& path, int width, int height) : path_(path) {
  sim::VideoConfig config;
  config.path = path;
  config.width = width;
  config.height = height;
  config.fps = kFps;
  config.threads = 1;  // the window's loop and the encoder share the machine with the run
  writer_ = std::make_unique<sim::VideoWriter>(config);
  last_.resize(static_cast<std::size_t>(width) * height * 3);
}

Recorder::~Recorder() = default;

long Recorder::frames() const { return writer_->frames(); }

// Frame k of the video shows the picture on screen at k / fps.
void Recorder::CatchUp() {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const long due = static_cast<long>(std::floor(wall * kFps));
  for (; written_ < due && written_ > 0; ++written_) writer_->AddFrame(last_.data());
}

void Recorder::Show(const std::uint8_t* rgb) {
  if (closed_) return;
  CatchUp();
  std::memcpy(last_.data(), rgb, last_.size());
  if (written_ == 0) {  // the first picture is frame 0
    writer_->AddFrame(last_.data());
    written_ = 1;
  }
}

void Recorder::Close() {
  if (closed_) return;
  closed_ = true;
  CatchUp();
  writer_->Close();
}

}  // namespace mm::view
