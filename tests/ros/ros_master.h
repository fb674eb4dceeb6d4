// A ROS master for one test: rosmaster on a free port of 127.0.0.1, with ROS_HOME and the log
// folder inside the test's own folder, stopped by its pid when the test ends (also when it
// fails: the ChildProcess destructor kills and reaps it). A master that does not come up
// fails the test with its output; it is never a skip.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/mmsim_process.h"

namespace mm::test {

/// A port the kernel just had free on 127.0.0.1 (bound to 0, then released).
inline int FreePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  int port = -1;
  if (s >= 0 && ::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    port = ntohs(addr.sin_port);
  }
  if (s >= 0) ::close(s);
  return port;
}

inline bool Accepts(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = s >= 0 && ::connect(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  if (s >= 0) ::close(s);
  return ok;
}

class RosTest : public MmsimProcessTest {
 public:
  static std::string Describe(const ChildProcess& p) {
    return "exit " + std::to_string(p.code()) + ", signal " + std::to_string(p.term_signal()) +
           "\nstdout:\n" + p.Out() + "\nstderr:\n" + p.Err();
  }

 protected:
  void SetUp() override {
    MmsimProcessTest::SetUp();
    if (HasFatalFailure()) return;
    const std::filesystem::path home = dir_ / "ros_home", log = dir_ / "ros_log";
    std::filesystem::create_directories(home);
    std::filesystem::create_directories(log);
    port_ = FreePort();
    ASSERT_GT(port_, 0) << "no free port on 127.0.0.1";
    env_ = {"ROS_MASTER_URI=http://127.0.0.1:" + std::to_string(port_), "ROS_IP=127.0.0.1",
            "ROS_HOME=" + home.string(), "ROS_LOG_DIR=" + log.string()};
    master_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"/usr/bin/rosmaster", "--core", "-p", std::to_string(port_)},
        dir_, env_, dir_ / "master_out.txt", dir_ / "master_err.txt");
    ASSERT_TRUE(master_->started());
    const bool up = WaitFor([&] { return Accepts(port_) || master_->Exited(); }, 30.0);
    ASSERT_TRUE(up && !master_->Exited())
        << "rosmaster did not start on port " << port_ << "\nstdout:\n"
        << master_->Out() << "\nstderr:\n"
        << master_->Err();
  }
  void TearDown() override {
    master_.reset();  // SIGKILL by pid, reaped
    MmsimProcessTest::TearDown();
  }

  /// `mmsim args...` as a child with this test's ROS environment; outputs in <name>.out/.err.
  std::unique_ptr<ChildProcess> StartRos(const std::string& name,
                                         const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {binary_.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    return StartProgram(name, argv);
  }
  std::unique_ptr<ChildProcess> StartProgram(const std::string& name,
                                             const std::vector<std::string>& argv) const {
    return std::make_unique<ChildProcess>(argv, dir_, env_, dir_ / (name + ".out"),
                                          dir_ / (name + ".err"));
  }
  int port_ = -1;
  std::vector<std::string> env_;
  std::unique_ptr<ChildProcess> master_;
};

}  // namespace mm::test
