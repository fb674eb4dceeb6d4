// A test fixture that runs the built mmsim binary ($MMSIM_BINARY_DIR/mmsim) in a scratch folder
// of its own and captures the exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/files.h"

namespace mm::test {

struct ProcessResult {
  int code = -1;  ///< the exit status; -1 when the process did not exit normally
  std::string out, err;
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

  /// Whether `program` is on PATH.
  static bool Have(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
  }

  std::filesystem::path binary_, source_, dir_;
};

}  // namespace mm::test
