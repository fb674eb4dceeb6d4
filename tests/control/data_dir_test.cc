#include "mm/control/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "common/files.h"

namespace mm::control {
namespace {

namespace fs = std::filesystem;

// A scratch tree: tree/prefix/{bin,share/mmsim/models}, tree/build, tree/build2, tree/src.
class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tree_ = test::CleanTempPath("mm_data_dir_", info->name());
    fs::create_directories(tree_ / "prefix" / "bin");
    fs::create_directories(tree_ / "build");
    fs::create_directories(tree_ / "build2");
    fs::create_directories(tree_ / "src");
    sources_.build_dir = (tree_ / "build").string();
    sources_.source_dir = (tree_ / "src").string();
    sources_.install_dir = "/nonexistent/prefix/share/mmsim";
  }
  void TearDown() override { fs::remove_all(tree_); }

  fs::path tree_;
  DataDirSources sources_;
};

TEST_F(DataDirTest, TheEnvironmentWinsOverEverything) {
  fs::create_directories(tree_ / "prefix" / "share" / "mmsim" / "models");
  sources_.env = "/my/data";
  sources_.executable = (tree_ / "prefix" / "bin" / "mmsim").string();
  EXPECT_EQ(ResolveDataDir(sources_), "/my/data");
  sources_.executable = (tree_ / "build" / "mmsim").string();
  EXPECT_EQ(ResolveDataDir(sources_), "/my/data");
}

TEST_F(DataDirTest, AnInstalledProgramFindsTheShareFolderBesideItsBin) {
  fs::create_directories(tree_ / "prefix" / "share" / "mmsim" / "models");
  sources_.executable = (tree_ / "prefix" / "bin" / "mmsim").string();
  EXPECT_EQ(fs::path(ResolveDataDir(sources_)),
            fs::canonical(tree_ / "prefix" / "share" / "mmsim"));
}

TEST_F(DataDirTest, AShareFolderWithoutModelsIsNotData) {
  fs::create_directories(tree_ / "prefix" / "share" / "mmsim" / "scenarios");
  sources_.executable = (tree_ / "prefix" / "bin" / "mmsim").string();
  EXPECT_EQ(ResolveDataDir(sources_), sources_.install_dir);
}

TEST_F(DataDirTest, AProgramInsideTheBuildTreeUsesTheSourceTree) {
  sources_.executable = (tree_ / "build" / "tests" / "some_test").string();
  EXPECT_EQ(ResolveDataDir(sources_), sources_.source_dir);
  sources_.build_dir += "/";  // a trailing separator names the same folder
  EXPECT_EQ(ResolveDataDir(sources_), sources_.source_dir);
}

TEST_F(DataDirTest, AProgramOutsideTheBuildTreeNeverReadsTheSourceTree) {
  // A sibling whose name merely starts like the build folder's is outside it.
  sources_.executable = (tree_ / "build2" / "consumer").string();
  EXPECT_EQ(ResolveDataDir(sources_), sources_.install_dir);
  sources_.executable = "/usr/bin/python3";
  EXPECT_EQ(ResolveDataDir(sources_), sources_.install_dir);
  sources_.executable.clear();  // no /proc
  EXPECT_EQ(ResolveDataDir(sources_), sources_.install_dir);
}

TEST_F(DataDirTest, ASymlinkedBuildTreeIsStillTheBuildTree) {
  fs::create_directory_symlink(tree_ / "build", tree_ / "build_link");
  sources_.build_dir = (tree_ / "build_link").string();
  sources_.executable = (tree_ / "build" / "mmsim").string();
  EXPECT_EQ(ResolveDataDir(sources_), sources_.source_dir);
}

// This test program runs inside the build tree, so DataDir() is its source tree unless
// MMSIM_DATA_DIR says otherwise.
TEST(DataDir, TheBuildTreesOwnProgramsUseTheirSourceTree) {
  const char* saved = std::getenv("MMSIM_DATA_DIR");
  const std::optional<std::string> previous =
      saved ? std::optional<std::string>(saved) : std::nullopt;
  ::unsetenv("MMSIM_DATA_DIR");
  EXPECT_EQ(fs::canonical(DataDir()), fs::canonical(MMSIM_SOURCE_DIR));
  ::setenv("MMSIM_DATA_DIR", "", 1);  // empty counts as unset
  EXPECT_EQ(fs::canonical(DataDir()), fs::canonical(MMSIM_SOURCE_DIR));
  ::setenv("MMSIM_DATA_DIR", "/somewhere/else", 1);
  EXPECT_EQ(DataDir(), "/somewhere/else");
  if (previous) {
    ::setenv("MMSIM_DATA_DIR", previous->c_str(), 1);
  } else {
    ::unsetenv("MMSIM_DATA_DIR");
  }
}

}  // namespace
}  // namespace mm::control
