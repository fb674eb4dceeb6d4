// mmsim upgrade: rewrites a file of the previous release in place and says what it changed;
// --check writes nothing and exits 1 when something would change; a bad file exits 2 with its
// file:line:col and leaves it as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/files.h"
#include "common/mmsim_process.h"

namespace {

using ::testing::HasSubstr;
using UpgradeCommandTest = ::mm::test::MmsimProcessTest;
using ::mm::test::ReadFile;

const char* const kOld =
    "# from the previous release\n"
    "duration_s: 0.1\n"
    "controller:\n"
    "  obstacles: {enabled: false, xi: 0.5}   # slow\n"
    "task:\n"
    "  trajectory:\n"
    "    type: line\n"
    "    line_offset_m: [0.1, 0, 0]\n";

TEST_F(UpgradeCommandTest, RewritesInPlaceAndTheFileRuns) {
  const std::string path = Write("old.yaml", kOld);
  EXPECT_NE(Mmsim("run old.yaml --out out").code, 0);
  const auto r = Mmsim("upgrade old.yaml");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("old.yaml:4:31: controller.obstacles.xi -> "
                               "controller.obstacles.xi_mps\n"));
  EXPECT_THAT(r.out, HasSubstr("old.yaml:8:5: task.trajectory.line_offset_m -> "
                               "task.trajectory.line.offset_m\n"));
  EXPECT_THAT(r.out, HasSubstr("2 keys in 1 of 1 file upgraded"));
  EXPECT_EQ(ReadFile(path),
            "# from the previous release\n"
            "duration_s: 0.1\n"
            "controller:\n"
            "  obstacles: {enabled: false, xi_mps: 0.5}   # slow\n"
            "task:\n"
            "  trajectory:\n"
            "    type: line\n"
            "    line: {offset_m: [0.1, 0, 0]}\n");
  const auto run = Mmsim("run old.yaml --out out");
  EXPECT_EQ(run.code, 0) << run.err;
  const auto again = Mmsim("upgrade --check old.yaml");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("0 keys in 0 of 1 file to upgrade"));
  // Nothing but the file is left in the folder (no temporary file).
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    entries += e.path().filename().string().find(".tmp") != std::string::npos;
  }
  EXPECT_EQ(entries, 0);
}

TEST_F(UpgradeCommandTest, CheckWritesNothingAndExits1) {
  const std::string path = Write("old.yaml", kOld);
  const auto r = Mmsim("upgrade --check old.yaml");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("old.yaml:4:31: controller.obstacles.xi -> "));
  EXPECT_THAT(r.out, HasSubstr("2 keys in 1 of 1 file to upgrade"));
  EXPECT_EQ(ReadFile(path), kOld);
}

TEST_F(UpgradeCommandTest, BadFilesExit2AndTheOthersAreStillUpgraded) {
  const std::string bad = Write("bad.yaml", "controller:\n  obstacles: {xi: 1, xi_mps: 1}\n");
  const std::string good = Write("good.yaml", kOld);
  Write("broken.yaml", "a: [1\n");
  const auto r = Mmsim("upgrade bad.yaml broken.yaml missing.yaml good.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:2:15: controller.obstacles.xi: given beside its new "
                               "name 'xi_mps'"));
  EXPECT_THAT(r.err, HasSubstr("broken.yaml:2:1: YAML syntax error"));
  EXPECT_THAT(r.err, HasSubstr("missing.yaml: expected a scenario file, found nothing"));
  EXPECT_THAT(r.out, HasSubstr("3 not readable as YAML or not upgradable"));
  EXPECT_EQ(ReadFile(bad), "controller:\n  obstacles: {xi: 1, xi_mps: 1}\n");
  EXPECT_THAT(ReadFile(good), HasSubstr("xi_mps: 0.5"));
}

TEST_F(UpgradeCommandTest, NeedsAFile) { EXPECT_EQ(Mmsim("upgrade").code, 2); }

}  // namespace
