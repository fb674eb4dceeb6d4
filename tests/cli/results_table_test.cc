// The one results-table writer (src/cli/results_table.*) through suite_summary.csv: the command's
// columns, then the union of every run's metric names in the order first seen, each cell the
// run's own metrics.csv text, blank where a run has no such metric or did not run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/mmsim_process.h"

namespace {

namespace fs = std::filesystem;
using ::mm::test::ReadFile;

using ResultsTableTest = ::mm::test::MmsimProcessTest;

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

TEST_F(ResultsTableTest, MetricColumnsAreTheUnionInFirstSeenOrder) {
  // a: the common metrics; b: a bad file; c (the pushing experiment, named after its file): the
  // barrel's metrics too.
  fs::create_directories(dir_ / "suite");
  Write("suite/a.yaml", "name: a\nduration_s: 0.1\n");
  Write("suite/b.yaml", "name: b\nfoo: 1\n");
  fs::copy(source_ / "scenarios/paper/fig11_pushing.yaml", dir_ / "suite" / "c.yaml");
  const auto r = Mmsim("suite suite --out out --set duration_s=0.1 --no-progress");
  ASSERT_EQ(r.code, 2) << r.err;  // the bad file

  const std::vector<std::string> a_lines = Split(ReadFile(dir_ / "out/a/metrics.csv"), '\n');
  const std::vector<std::string> c_lines = Split(ReadFile(dir_ / "out/c/metrics.csv"), '\n');
  ASSERT_GE(a_lines.size(), 2u);
  ASSERT_GE(c_lines.size(), 2u);
  const std::vector<std::string> a_names = Split(a_lines[0], ','),
                                 a_values = Split(a_lines[1], ',');
  const std::vector<std::string> c_names = Split(c_lines[0], ','),
                                 c_values = Split(c_lines[1], ',');
  std::vector<std::string> names = a_names;
  for (const std::string& n : c_names) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  ASSERT_GT(names.size(), a_names.size()) << "the pushing run adds metrics of its own";

  const std::vector<std::string> rows = Split(ReadFile(dir_ / "out/suite_summary.csv"), '\n');
  ASSERT_EQ(rows.size(), 5u);  // header, a, b, c, and the final newline
  EXPECT_EQ(rows[4], "");
  std::string header = "name,file,status,wall_time_s,sim_time_s";
  for (const std::string& n : names) header += "," + n;
  EXPECT_EQ(rows[0], header);

  auto expect_row = [&](const std::string& row, const std::vector<std::string>& own_names,
                        const std::vector<std::string>& own_values) {
    const std::vector<std::string> cells = Split(row, ',');
    ASSERT_EQ(cells.size(), 5 + names.size()) << row;
    EXPECT_EQ(cells[2], "ok");
    EXPECT_FALSE(cells[3].empty());
    EXPECT_EQ(cells[4], "0.104");  // 13 ticks of 8 ms
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto it = std::find(own_names.begin(), own_names.end(), names[i]);
      const std::string want = it == own_names.end() ? "" : own_values[it - own_names.begin()];
      EXPECT_EQ(cells[5 + i], want) << names[i];
    }
  };
  EXPECT_EQ(rows[1].rfind("\"a\",\"suite/a.yaml\",ok,", 0), 0u) << rows[1];
  expect_row(rows[1], a_names, a_values);
  EXPECT_EQ(rows[2], "\"\",\"suite/b.yaml\",bad file,," + std::string(names.size(), ','));
  EXPECT_EQ(rows[3].rfind("\"c\",\"suite/c.yaml\",ok,", 0), 0u) << rows[3];
  expect_row(rows[3], c_names, c_values);
}

}  // namespace
