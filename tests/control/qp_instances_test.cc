// QpSolver on the recorded controller instances (tests/data: the first 500 of each set in
// shared/qp_instances), against the reference solutions, cold and warm.
#include "common/qp_instances.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "mm/control/qp.h"

namespace mm::control {
namespace {

using mm::testing::QpInstance;
using ::testing::HasSubstr;

// The references agree with two independent solvers to about 1e-11 (README); 1e-8 leaves room
// for the conditioning of the stress set and is far below what the controller can notice.
constexpr double kMatchTol = 1e-8;

std::string DataPath(const std::string& file) {
  const char* env = std::getenv("MMSIM_SOURCE_DIR");
  const std::string root = env != nullptr && *env != '\0' ? env : MMSIM_SOURCE_DIR;
  return root + "/tests/data/" + file;
}

enum class Stage { kQp1, kQp2, kQp2Chained };

struct Tally {
  int solved = 0;
  int failures = 0;  // not kOptimal, or off the reference by more than kMatchTol
  double worst = 0.0;
  long iterations = 0;
};

// Solves every instance of a set in file order. Warm: one solver per stage carries its active
// set across consecutive ticks of a trajectory and is reset at each trajectory's start.
Tally SolveSet(const std::vector<QpInstance>& set, Stage stage, bool warm) {
  QpSolver qp1(mm::testing::kQpN, mm::testing::kQpMaxObs, 0);
  QpSolver qp2(mm::testing::kQpN, mm::testing::kQpMaxObs, mm::testing::kQpTaskDim);
  qp1.mutable_settings().warm_start = warm;
  qp2.mutable_settings().warm_start = warm;
  QpProblem p1 = mm::testing::MakeQpProblem();
  QpProblem p2 = mm::testing::MakeQpProblem();
  Tally tally;
  for (const auto& [begin, end] : mm::testing::Trajectories(set)) {
    qp1.ResetWarmStart();
    qp2.ResetWarmStart();
    for (int i = begin; i < end; ++i) {
      const QpInstance& inst = set[i];
      mm::testing::BuildQp1(inst, &p1);
      const QpSolution& s1 = qp1.Solve(p1);
      Eigen::Matrix<double, 9, 1> u1 = s1.x;
      const bool ok1 = s1.status == QpStatus::kOptimal;
      double err = 0.0;
      bool ok = ok1;
      if (stage == Stage::kQp1) {
        err = (s1.x - inst.u1).lpNorm<Eigen::Infinity>();
        tally.iterations += s1.iterations;
      } else {
        mm::testing::BuildQp2(inst, stage == Stage::kQp2 ? inst.u1 : u1, &p2);
        const QpSolution& s2 = qp2.Solve(p2);
        ok = s2.status == QpStatus::kOptimal && (stage == Stage::kQp2 || ok1);
        err = (s2.x - inst.u2).lpNorm<Eigen::Infinity>();
        tally.iterations += s2.iterations;
      }
      ++tally.solved;
      tally.worst = std::max(tally.worst, err);
      if (!ok || !(err <= kMatchTol)) {
        if (tally.failures < 5) {
          ADD_FAILURE() << "trajectory " << inst.traj << " step " << inst.step << " (line "
                        << inst.line << "): error " << err << (ok ? "" : ", not optimal");
        }
        ++tally.failures;
      }
    }
  }
  return tally;
}

class QpInstancesTest : public ::testing::TestWithParam<const char*> {
 protected:
  static const std::vector<QpInstance>& Set(const std::string& file) {
    static std::map<std::string, std::vector<QpInstance>> cache;
    auto it = cache.find(file);
    if (it == cache.end())
      it = cache.emplace(file, mm::testing::ReadQpInstances(DataPath(file))).first;
    return it->second;
  }
  void Check(Stage stage, bool warm) {
    const auto& set = Set(GetParam());
    ASSERT_EQ(set.size(), 500u);
    const Tally t = SolveSet(set, stage, warm);
    EXPECT_EQ(t.failures, 0);
    EXPECT_LE(t.worst, kMatchTol);
    RecordProperty("worst_error", std::to_string(t.worst));
    std::printf("    %s: worst |x - ref|_inf = %.3g, mean iterations %.3f\n", GetParam(), t.worst,
                static_cast<double>(t.iterations) / t.solved);
  }
};

TEST_P(QpInstancesTest, Qp1Cold) { Check(Stage::kQp1, false); }
TEST_P(QpInstancesTest, Qp1Warm) { Check(Stage::kQp1, true); }
// QP2's equality right-hand side is A u1 with the reference u1, as in the README.
TEST_P(QpInstancesTest, Qp2Cold) { Check(Stage::kQp2, false); }
TEST_P(QpInstancesTest, Qp2Warm) { Check(Stage::kQp2, true); }
// The hierarchy as the controller runs it: A u = A u1 with this solver's own QP1 solution.
TEST_P(QpInstancesTest, Qp2ChainedCold) { Check(Stage::kQp2Chained, false); }
TEST_P(QpInstancesTest, Qp2ChainedWarm) { Check(Stage::kQp2Chained, true); }

INSTANTIATE_TEST_SUITE_P(Sets, QpInstancesTest,
                         ::testing::Values("qp_nominal_500.txt", "qp_stress_500.txt"),
                         [](const auto& info) {
                           return std::string(info.param).find("nominal") != std::string::npos
                                      ? std::string("Nominal")
                                      : std::string("Stress");
                         });

TEST(QpInstancesTest, WarmStartNeedsNoMoreIterationsThanCold) {
  for (const char* file : {"qp_nominal_500.txt", "qp_stress_500.txt"}) {
    const auto set = mm::testing::ReadQpInstances(DataPath(file));
    for (Stage stage : {Stage::kQp1, Stage::kQp2}) {
      const Tally cold = SolveSet(set, stage, false);
      const Tally warm = SolveSet(set, stage, true);
      EXPECT_LE(warm.iterations, cold.iterations) << file;
    }
  }
}

// ---- the reader's error messages ----------------------------------------------------------

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string ValidRecord() {
  std::string s = "instance 0 0 1\nA";
  for (int i = 0; i < 54; ++i) s += " 0.5";
  s += "\nb 1 2 3 4 5 6\nQd 1 1 1 1 1 1\nlb";
  for (int i = 0; i < 9; ++i) s += " -1";
  s += "\nub";
  for (int i = 0; i < 9; ++i) s += " 1";
  s += "\nobs 1 0 0.5\n";
  for (const char* key : {"g2", "u1", "u2"}) {
    s += key;
    for (int i = 0; i < 9; ++i) s += " 0";
    s += "\n";
  }
  return s;
}

TEST(QpInstancesReaderTest, ReadsAValidRecord) {
  const auto set =
      mm::testing::ReadQpInstances(WriteTemp("qp_ok.txt", "# header\n" + ValidRecord()));
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set[0].obs.size(), 1u);
  EXPECT_EQ(set[0].A(5, 8), 0.5);
  EXPECT_EQ(set[0].b[5], 6.0);
}

TEST(QpInstancesReaderTest, NamesFileAndLineOfABadNumber) {
  std::string text = "# header\n" + ValidRecord();
  text.replace(text.find("b 1 2 3"), 7, "b 1 x 3");
  const std::string path = WriteTemp("qp_bad_number.txt", text);
  try {
    mm::testing::ReadQpInstances(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":4:"));
    EXPECT_THAT(e.what(), HasSubstr("'x' is not a number"));
  }
}

TEST(QpInstancesReaderTest, NamesAShortRecordAndAMissingOne) {
  std::string text = ValidRecord();
  text.replace(text.find("Qd 1 1 1 1 1 1"), 14, "Qd 1 1 1");
  EXPECT_THAT([&] { mm::testing::ReadQpInstances(WriteTemp("qp_short.txt", text)); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr(":4: record 'Qd' needs 6")));
  std::string truncated = ValidRecord();
  truncated = truncated.substr(0, truncated.find("g2"));
  EXPECT_THAT([&] { mm::testing::ReadQpInstances(WriteTemp("qp_trunc.txt", truncated)); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("expected 'g2'")));
  EXPECT_THAT([&] { mm::testing::ReadQpInstances("/nonexistent/qp.txt"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent/qp.txt")));
}

}  // namespace
}  // namespace mm::control
