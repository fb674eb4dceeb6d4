#include "mm/sim/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace mm::sim {
namespace {

bool IsExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// write() that never raises SIGPIPE: a dead ffmpeg must become an exception, not kill mmsim.
// SIGPIPE is blocked in this thread while writing, and a SIGPIPE raised meanwhile is consumed.
bool WriteAll(int fd, const std::uint8_t* data, std::size_t size) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool ok = true, got_epipe = false;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      got_epipe = errno == EPIPE;
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  if (got_epipe) {
    const timespec zero{0, 0};
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE)) sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string FindExecutable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return IsExecutableFile(name) ? name : "";
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    if (IsExecutableFile(candidate)) return candidate;
  }
  return "";
}

VideoWriter::VideoWriter(const VideoConfig& config) : config_(config) {
  if (config_.path.empty()) throw std::invalid_argument("video: empty output path");
  if (config_.width < 16 || config_.height < 16 || config_.width > 4096 || config_.height > 4096 ||
      config_.width % 2 != 0 || config_.height % 2 != 0) {
    throw std::invalid_argument("video: size " + std::to_string(config_.width) + "x" +
                                std::to_string(config_.height) +
                                ": expected even width and height in 16..4096");
  }
  if (!(config_.fps > 0.0 && config_.fps <= 240.0)) {
    throw std::invalid_argument("video: fps " + Number(config_.fps) + ": expected 0 < fps <= 240");
  }
  if (config_.crf < 0 || config_.crf > 51) {
    throw std::invalid_argument("video: crf " + std::to_string(config_.crf) + ": expected 0..51");
  }
  if (config_.threads < 0 || config_.threads > 64) {
    throw std::invalid_argument("video: threads " + std::to_string(config_.threads) +
                                ": expected 0..64");
  }
  const std::string ffmpeg = FindExecutable(config_.ffmpeg);
  if (ffmpeg.empty()) {
    throw std::runtime_error("video: " + config_.ffmpeg +
                             " not found on PATH; install it (e.g. apt-get install ffmpeg) or "
                             "leave out --video");
  }
  {
    const std::string::size_type slash = config_.path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : config_.path.substr(0, slash + 1);
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      throw std::runtime_error("video: cannot write " + config_.path + ": no folder " + dir);
    }
  }
  tmp_path_ = config_.path + ".tmp";
  log_path_ = config_.path + ".ffmpeg.log";

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("video: pipe: ") + std::strerror(errno));
  }
  const std::string size = std::to_string(config_.width) + "x" + std::to_string(config_.height);
  const std::vector<std::string> args = {
      ffmpeg, "-nostdin", "-y", "-hide_banner", "-loglevel", "error",
      // input: raw RGB frames on stdin at the video clock
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", Number(config_.fps), "-i", "pipe:0",
      // output: H.264 in yuv420p (plays everywhere), moov atom first for streaming
      "-an", "-c:v", "libx264", "-preset", "veryfast", "-crf", std::to_string(config_.crf),
      "-threads", std::to_string(config_.threads),  // 0: ffmpeg's choice
      "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", tmp_path_};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // The child starts with SIGPIPE at its default action whatever this process does with it.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  const int rc = posix_spawn(&pid_, ffmpeg.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw std::runtime_error("video: cannot start " + ffmpeg + ": " + std::strerror(rc));
  }
  fd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (!closed_) Abort();
}

std::string VideoWriter::FfmpegLog() const {
  std::ifstream in(log_path_);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.empty() ? "(no message)" : text;
}

void VideoWriter::AddFrame(const std::uint8_t* rgb) {
  if (closed_) throw std::logic_error("video: AddFrame after Close");
  const std::size_t bytes =
      static_cast<std::size_t>(config_.width) * static_cast<std::size_t>(config_.height) * 3;
  if (!WriteAll(fd_, rgb, bytes)) {
    const std::string log = FfmpegLog();
    Abort();
    throw std::runtime_error("video: ffmpeg stopped while encoding " + config_.path + ": " + log);
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (closed_) return;
  closed_ = true;
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    const std::string log = FfmpegLog();
    std::remove(tmp_path_.c_str());
    std::remove(log_path_.c_str());
    throw std::runtime_error("video: ffmpeg failed to write " + config_.path + ": " + log);
  }
  std::remove(log_path_.c_str());
  if (std::rename(tmp_path_.c_str(), config_.path.c_str()) != 0) {
    throw std::runtime_error("video: cannot rename " + tmp_path_ + " to " + config_.path + ": " +
                             std::strerror(errno));
  }
}

void VideoWriter::Abort() {
  closed_ = true;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  std::remove(tmp_path_.c_str());
  std::remove(log_path_.c_str());
}

}  // namespace mm::sim
