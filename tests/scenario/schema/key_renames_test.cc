// The table of renamed keys (key_renames.h): every row has a shape the upgrade can rewrite and
// names a key of today's schema; the reader refuses an old key naming its new one, at the key's
// file:line:col; every shipped scenario file already spells today's keys.
#include "scenario/schema/key_renames.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/schema/upgrade.h"

namespace mm::scenario::detail {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenarioString(yaml, "test.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "<no ScenarioError>";
}

std::string Parent(const std::string& path) {
  const auto cut = path.find_last_of('.');
  return cut == std::string::npos ? "" : path.substr(0, cut + 1);
}

TEST(KeyRenames, EveryRowMovesAKeyWithinOrBelowItsMapOnce) {
  std::set<std::string> old_paths;
  for (const KeyRename& r : KeyRenames()) {
    SCOPED_TRACE(r.old_path);
    const std::string old_path = r.old_path, new_path = r.new_path;
    EXPECT_TRUE(old_paths.insert(old_path).second) << "two rows for one old key";
    EXPECT_NE(old_path, new_path);
    EXPECT_EQ(new_path.rfind(Parent(old_path), 0), 0u) << "the new path leaves the old's map";
    EXPECT_EQ(GenericPath(new_path), new_path);
    EXPECT_THAT(std::string(r.since), ::testing::MatchesRegex("[0-9]+\\.[0-9]+\\.[0-9]+"));
    EXPECT_EQ(FindKeyRename(old_path), &r);
    EXPECT_EQ(FindKeyRename(new_path), nullptr) << "a new name renamed again: chain the rows";
  }
}

// The new path is a key the reader knows (a bad value is a type error, not an unknown key);
// the old one is refused with the new one's name.
TEST(KeyRenames, NewPathsAreTodaysKeysAndOldOnesAreRefused) {
  for (const KeyRename& r : KeyRenames()) {
    SCOPED_TRACE(r.old_path);
    const std::string new_error = Error("", {std::string(r.new_path) + "=oops"});
    EXPECT_THAT(new_error, AllOf(HasSubstr(": expected"), Not(HasSubstr("unknown key")),
                                 Not(HasSubstr("renamed"))));
    EXPECT_THAT(Error("", {std::string(r.old_path) + "=1"}),
                AllOf(HasSubstr("renamed since " + std::string(r.since)),
                      HasSubstr("(" + std::string(r.new_path) + ")"), HasSubstr("mmsim upgrade")));
  }
}

TEST(KeyRenames, GenericPathDropsIndices) {
  EXPECT_EQ(GenericPath("faults[3].count"), "faults[].count");
  EXPECT_EQ(GenericPath("environment.obstacles[12].path[0].t_s"),
            "environment.obstacles[].path[].t_s");
  EXPECT_EQ(GenericPath("task.trajectory.line_offset_m"), "task.trajectory.line_offset_m");
  EXPECT_EQ(FindKeyRename("controller.obstacles.xi[0]"), nullptr);
}

TEST(KeyRenames, NewKeyBelowParent) {
  EXPECT_EQ(NewKeyBelowParent(*FindKeyRename("task.trajectory.line_offset_m")), "line.offset_m");
  EXPECT_EQ(NewKeyBelowParent(*FindKeyRename("controller.joint_limits.xi")), "xi_radps");
}

// A file of the previous release, as a user would try it: refused at the key, naming the new
// one (a sub-map's key for a move) and the command that rewrites the file.
TEST(KeyRenames, ReaderNamesTheNewKeyAtTheOldOnesPosition) {
  EXPECT_THAT(
      Error("task:\n  trajectory:\n    type: line\n    line_offset_m: [1, 0, 0]\n"),
      HasSubstr("test.yaml:4:5: task.trajectory.line_offset_m: key 'line_offset_m' in "
                "task.trajectory was renamed since 0.1.0; did you mean 'line.offset_m' "
                "(task.trajectory.line.offset_m)? `mmsim upgrade FILE` rewrites a file to the "
                "new names"));
  EXPECT_THAT(Error("controller: {obstacles: {influence_m: 1, xi: 0.5}}\n"),
              HasSubstr("test.yaml:1:42: controller.obstacles.xi: key 'xi' in "
                        "controller.obstacles was renamed since 0.1.0; did you mean 'xi_mps' "
                        "(controller.obstacles.xi_mps)?"));
  EXPECT_THAT(Error("", {"controller.joint_limits.xi=0.2"}),
              HasSubstr("--set controller.joint_limits.xi=0.2: key 'xi' in "
                        "controller.joint_limits was renamed since 0.1.0; did you mean "
                        "'xi_radps'"));
  // Any other unknown key: the near miss and the valid keys, as before.
  EXPECT_THAT(Error("controller: {obstacles: {xi_mp: 0.5}}\n"),
              AllOf(HasSubstr("unknown key 'xi_mp' in controller.obstacles; did you mean "
                              "'xi_mps'?"),
                    HasSubstr("[valid: enabled, influence_m, safety_m, xi_mps,")));
}

// The shipped files and the table agree: nothing left to upgrade.
TEST(KeyRenames, ShippedScenarioFilesSpellTodaysKeys) {
  int files = 0;
  for (const char* folder : {"scenarios", "examples", "tests/fuzz/corpus"}) {
    const std::filesystem::path root = ::mm::test::SourceDir() + "/" + folder;
    if (!std::filesystem::exists(root)) continue;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
      if (e.path().extension() != ".yaml") continue;
      SCOPED_TRACE(e.path().string());
      ++files;
      EXPECT_TRUE(
          UpgradeScenarioText(::mm::test::ReadFile(e.path()), e.path().string()).changes.empty());
    }
  }
  EXPECT_GT(files, 50);
}

}  // namespace
}  // namespace mm::scenario::detail
