// A test fixture that runs the built mmsim binary ($MMSIM_BINARY_DIR/mmsim) in a scratch folder
// of its own and captures the exit code, stdout and stderr.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

#include "common/files.h"

namespace mm::test {

struct ProcessResult {
  int code = -1;  ///< the exit status; -1 when the process did not exit normally
  std::string out, err;
};

/// Polls `done` every 20 ms until it holds or `timeout_s` pass; returns whether it held. For
/// waiting on a child on a loaded machine without a fixed sleep.
inline bool WaitFor(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

/// A running program (fork + exec, no shell) whose stdout and stderr go to files, for tests
/// that signal it while it runs. The destructor kills (SIGKILL) and reaps it if still running.
class ChildProcess {
 public:
  /// Runs `argv[0]` with `argv` in folder `cwd`, the environment plus `env` ("KEY=value").
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
               const std::vector<std::string>& env, const std::filesystem::path& out,
               const std::filesystem::path& err)
      : out_(out), err_(err) {
    // Everything the child needs is built before fork: after it, only async-signal-safe calls.
    std::vector<std::string> env_strings;
    for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
    env_strings.insert(env_strings.end(), env.begin(), env.end());
    std::vector<char*> envp, args;
    for (std::string& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<std::string> argv_copy = argv;
    for (std::string& a : argv_copy) args.push_back(a.data());
    args.push_back(nullptr);
    const std::string cwd_s = cwd.string(), out_s = out.string(), err_s = err.string();
    pid_ = ::fork();
    if (pid_ == 0) {
      const int in = ::open("/dev/null", O_RDONLY);
      const int o = ::open(out_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || o < 0 || e < 0 || ::dup2(in, 0) < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0 ||
          ::chdir(cwd_s.c_str()) != 0) {
        ::_exit(127);
      }
      ::execve(args[0], args.data(), envp.data());
      ::_exit(127);
    }
  }
  ~ChildProcess() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  bool Signal(int signo) const { return pid_ > 0 && !reaped_ && ::kill(pid_, signo) == 0; }

  /// Whether it has exited, reaping it if so (then code() and the outputs are final).
  bool Exited() {
    if (reaped_) return true;
    int status = 0;
    if (pid_ <= 0 || ::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    reaped_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    term_signal_ = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return true;
  }
  /// Waits up to `timeout_s` for the exit; false if it is still running.
  bool Wait(double timeout_s) {
    return WaitFor([this] { return Exited(); }, timeout_s);
  }
  int code() const { return code_; }  ///< exit status; -1 if killed by a signal or running
  int term_signal() const { return term_signal_; }
  std::string Out() const { return ReadFile(out_); }
  std::string Err() const { return ReadFile(err_); }

 private:
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  int code_ = -1, term_signal_ = 0;
};

class MmsimProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* bin = std::getenv("MMSIM_BINARY_DIR");
    const char* src = std::getenv("MMSIM_SOURCE_DIR");
    ASSERT_NE(bin, nullptr) << "MMSIM_BINARY_DIR is not set (CMake sets it for ctest)";
    ASSERT_NE(src, nullptr) << "MMSIM_SOURCE_DIR is not set (CMake sets it for ctest)";
    binary_ = std::filesystem::path(bin) / "mmsim";
    source_ = src;
    ASSERT_TRUE(std::filesystem::exists(binary_)) << binary_ << " was not built";
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = CleanTempPath("mm_cli_", std::string(info->test_suite_name()) + "_" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Writes `text` to `name` inside the test's folder; returns the full path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

  /// Runs `env mmsim args` (already shell-quoted where needed) from the test's folder.
  ProcessResult Mmsim(const std::string& args, const std::string& env = "") const {
    const std::filesystem::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = "cd '" + dir_.string() + "' && " + env + " '" + binary_.string() +
                            "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                            "' </dev/null";
    const int status = std::system(cmd.c_str());
    ProcessResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadFile(out);
    r.err = ReadFile(err);
    return r;
  }

  /// Starts `mmsim args...` in the test's folder without waiting (stdout and stderr go to
  /// child_stdout.txt and child_stderr.txt there); `env` adds "KEY=value" entries.
  std::unique_ptr<ChildProcess> Start(const std::vector<std::string>& args,
                                      const std::vector<std::string>& env = {}) const {
    std::vector<std::string> argv = {binary_.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    return std::make_unique<ChildProcess>(argv, dir_, env, dir_ / "child_stdout.txt",
                                          dir_ / "child_stderr.txt");
  }

  /// Whether `program` is on PATH.
  static bool Have(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
  }

  std::filesystem::path binary_, source_, dir_;
};

}  // namespace mm::test
