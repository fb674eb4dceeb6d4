// An Xvfb server of a test's own: a free display number, -nolisten tcp, its own cookie file
// and log in a temporary folder. Started once per test program and stopped by its pid (also
// when a test failed: the destructor). A server that does not start is a failure with its log,
// never a skip: the viewer's tests are worth nothing on a machine that silently skips them.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/mmsim_process.h"

namespace mm::test {

class XvfbServer {
 public:
  /// Tries display numbers from a per-process start until one starts; `error()` says why not.
  XvfbServer() {
    dir_ = CleanTempPath("mm_xvfb_", std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    auth_ = dir_ / "Xauthority";
    const int first = 100 + static_cast<int>(::getpid() % 400);
    for (int n = first; n < first + 20 && !running(); ++n) TryDisplay(n);
  }
  ~XvfbServer() {
    if (server_ && server_->started() && !server_->Exited()) {
      server_->Signal(SIGTERM);
      if (!server_->Wait(5.0)) server_->Signal(SIGKILL);
      server_->Wait(5.0);
    }
    server_.reset();
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  XvfbServer(const XvfbServer&) = delete;
  XvfbServer& operator=(const XvfbServer&) = delete;

  bool running() const { return display_ >= 0; }
  /// The environment a client needs: {"DISPLAY=:N", "XAUTHORITY=..."}.
  std::vector<std::string> env() const {
    return {"DISPLAY=:" + std::to_string(display_), "XAUTHORITY=" + auth_.string()};
  }
  /// The same as a shell prefix ("DISPLAY=:N XAUTHORITY='...'").
  std::string shell_env() const {
    return "DISPLAY=:" + std::to_string(display_) + " XAUTHORITY='" + auth_.string() + "'";
  }
  const std::string& error() const { return error_; }

 private:
  void TryDisplay(int n) {
    const std::string lock = "/tmp/.X" + std::to_string(n) + "-lock";
    const std::string socket = "/tmp/.X11-unix/X" + std::to_string(n);
    if (std::filesystem::exists(lock) || std::filesystem::exists(socket)) return;
    // A random cookie, so that only this test's clients can connect.
    std::mt19937_64 rng(std::random_device{}());
    char cookie[33];
    std::snprintf(cookie, sizeof cookie, "%016llx%016llx", static_cast<unsigned long long>(rng()),
                  static_cast<unsigned long long>(rng()));
    const std::string add = "xauth -q -f '" + auth_.string() + "' add :" + std::to_string(n) +
                            " . " + cookie + " >/dev/null 2>&1";
    if (std::system(add.c_str()) != 0) {
      error_ = "xauth could not write " + auth_.string();
      return;
    }
    const std::filesystem::path log = dir_ / ("xvfb-" + std::to_string(n) + ".log");
    auto server = std::make_unique<ChildProcess>(
        std::vector<std::string>{"/usr/bin/Xvfb", ":" + std::to_string(n), "-nolisten", "tcp",
                                 "-auth", auth_.string(), "-screen", "0", "1920x1080x24",
                                 "-fbdir", dir_.string()},
        dir_, std::vector<std::string>{}, dir_ / "xvfb.out", log);
    const bool up = WaitFor([&] { return server->Exited() || std::filesystem::exists(socket); }, 20.0);
    if (!up || server->Exited()) {
      error_ = "Xvfb :" + std::to_string(n) + " did not start; its log:\n" + ReadFile(log);
      if (!server->Exited()) server->Signal(SIGKILL);
      return;
    }
    server_ = std::move(server);
    display_ = n;
  }

  std::filesystem::path dir_, auth_;
  std::unique_ptr<ChildProcess> server_;
  int display_ = -1;
  std::string error_ = "no free display number";
};

}  // namespace mm::test
