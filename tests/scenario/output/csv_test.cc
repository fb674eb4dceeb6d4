#include "mm/scenario/output/csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mm_csv_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string Read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

std::string Format(double v) {
  char buf[kMaxNumberChars];
  return std::string(buf, FormatCsvNumber(v, buf));
}

TEST_F(CsvTest, HeaderAndRowsExactText) {
  const std::string path = Path("timeseries.csv");
  {
    CsvWriter csv(path, {"t_s", "ee_pos_err_m", "fz_N"});
    EXPECT_EQ(csv.num_columns(), 3u);
    csv.AppendRow({0.0, 0.001, -10.0});
    const double row[] = {0.008, 1.0 / 3.0, 2.5e-7};
    csv.AppendRow(row, 3);
    csv.AppendRow(std::vector<double>{0.016, 12345678912.0, -0.0});
    EXPECT_EQ(csv.num_rows(), 3);
    csv.Commit();
    EXPECT_TRUE(csv.committed());
  }
  EXPECT_EQ(Read(path),
            "t_s,ee_pos_err_m,fz_N\n"
            "0,0.001,-10\n"
            "0.008,0.333333333,2.5e-07\n"
            "0.016,1.23456789e+10,-0\n");
}

TEST_F(CsvTest, FormattingMatchesPrintfAndIsDeterministic) {
  const double values[] = {0.0,     1.0,       -1.5,      3.141592653589793, 1e-300,
                           6.02e23, 0.1 + 0.2, 123456789, 1234567891,        -2.5e-5,
                           0.125,   1.0 / 7.0, 1e21,      4.9e-324};
  for (double v : values) {
    char expected[64];
    std::snprintf(expected, sizeof(expected), "%.9g", v);
    EXPECT_EQ(Format(v), expected) << v;
    EXPECT_EQ(Format(v), Format(v));
  }
  EXPECT_EQ(Format(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(Format(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(Format(-std::numeric_limits<double>::infinity()), "-inf");
  // The longest output fits the documented bound.
  EXPECT_LE(Format(-1.23456789e-300).size(), kMaxNumberChars);
}

TEST_F(CsvTest, NothingAtTheFinalPathUntilCommit) {
  const std::string path = Path("run.csv");
  CsvWriter csv(path, {"t_s", "x_m"});
  for (int i = 0; i < 20000; ++i) csv.AppendRow({i * 0.008, 1.0 * i});  // forces flushes
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path + ".tmp"));
  csv.Commit();
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const std::string text = Read(path);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 20001);
  EXPECT_THAT(text, HasSubstr("\n159.992,19999\n"));
}

TEST_F(CsvTest, TempRemovedIfNotCommitted) {
  const std::string path = Path("interrupted.csv");
  {
    CsvWriter csv(path, {"t_s"});
    csv.AppendRow({1.0});
    EXPECT_TRUE(fs::exists(path + ".tmp"));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(CsvTest, BadUse) {
  EXPECT_THROW(CsvWriter(Path("a.csv"), {}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(Path("a.csv"), {"a,b"}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(Path("a.csv.tmp")));
  CsvWriter csv(Path("b.csv"), {"a", "b"});
  EXPECT_THROW(csv.AppendRow({1.0}), std::invalid_argument);
  try {
    CsvWriter missing(Path("no/such/dir/c.csv"), {"a"});
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot create '" + Path("no/such/dir/c.csv.tmp") + "'"));
  }
}

TEST_F(CsvTest, WriteFileAtomically) {
  const std::string path = Path("scenario.yaml");
  WriteFileAtomically(path, "name: x\n");
  EXPECT_EQ(Read(path), "name: x\n");
  WriteFileAtomically(path, "name: y\n");  // replaces
  EXPECT_EQ(Read(path), "name: y\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_THROW(WriteFileAtomically(Path("no/dir/x"), "x"), std::runtime_error);
}

TEST_F(CsvTest, MetricsCsvOneHeaderOneRow) {
  const std::string path = Path("metrics.csv");
  const Metrics metrics = {{"rms_pos_err_m", 0.0123}, {"qp_failures", 0}, {"effort", 1.0 / 3.0}};
  WriteMetricsCsv(path, metrics);
  EXPECT_EQ(Read(path), "rms_pos_err_m,qp_failures,effort\n0.0123,0,0.333333333\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(CsvQuoted, QuotesAndDoublesInnerQuotes) {
  EXPECT_EQ(CsvQuoted("plain"), "\"plain\"");
  EXPECT_EQ(CsvQuoted(""), "\"\"");
  EXPECT_EQ(CsvQuoted("a,\"b\"\"c"), "\"a,\"\"b\"\"\"\"c\"");
}

// The output-size estimate relies on kLongestNumberChars: the longest texts are reached and
// never passed, here and over a sweep of magnitudes and digit patterns.
TEST(FormatCsvNumber, LongestTextIsKLongestNumberChars) {
  char buf[kMaxNumberChars];
  EXPECT_EQ(FormatCsvNumber(-1.23456789e-100, buf), kLongestNumberChars);
  EXPECT_EQ(FormatCsvNumber(-std::numeric_limits<double>::denorm_min(), buf),
            16u);  // -4.94065646e-324
  EXPECT_EQ(FormatCsvNumber(-0.000123456789, buf), 15u);
  EXPECT_EQ(FormatCsvNumber(-1.23456789e-05, buf), 15u);
  std::size_t longest = 0;
  for (int e = -320; e <= 308; ++e) {
    for (double m : {1.0, 1.23456789, 9.87654321, 9.99999999, 1.00000001}) {
      for (double sign : {1.0, -1.0}) {
        longest = std::max(longest, FormatCsvNumber(sign * m * std::pow(10.0, e), buf));
      }
    }
  }
  EXPECT_EQ(longest, kLongestNumberChars);
}

}  // namespace
}  // namespace mm::scenario
