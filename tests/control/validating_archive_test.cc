// ValidatingArchive: a config is checked against its declaration, and each message says the
// config and field, what was expected and what was found.
#include "mm/control/validating_archive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/thrown_message.h"
#include "mm/control/damper_gains.h"
#include "mm/control/footprint.h"

namespace mm::control {
namespace {

using test::ThrownMessage;
using ::testing::HasSubstr;

struct Part {
  double x = 1.0;
};

template <class A>
void Fields(A& a, Part& p) {
  a.Number("x", &p.x, {kPositive, "m", "a length"});
}

struct Demo {
  double rate_hz = 10.0;
  double period_s = 0.5;
  int count = 3;
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  FootprintShape shape = FootprintShape::kBox;
  std::vector<Part> parts = {Part{}, Part{}};
  std::vector<Eigen::Vector3d> path = {Eigen::Vector3d::Zero()};
  Part inner;
};

RuleError PeriodWithinRate(const Demo& d) {
  if (d.period_s * d.rate_hz >= 1.0) return {};
  return {"period_s", "expected period_s >= 1 / rate_hz, found " + FormatNumber(d.period_s)};
}

template <class A>
void Fields(A& a, Demo& d) {
  a.Number("rate_hz", &d.rate_hz,
           {kPositive, "Hz", "a rate", Limit{0.1, 1e4, "Hz", "a sample every 10 s at most"}});
  a.Number("period_s", &d.period_s, {kPositive, "s", "a period", {}, [](double v) {
                                       return v <= 1.0 ? std::string()
                                                       : std::string("a period of at most 1 s");
                                     }});
  a.Integer("count", &d.count, {1, 5, "how many"});
  a.template Vector<2>("axis", &d.axis, {kAny, "", "an axis", false, true});
  a.Enum("shape", &d.shape, "a footprint", EnumChoices<FootprintShape, 3>(), "the shape");
  a.List("parts", &d.parts, ListSpec{"parts", "", "", 2, false},
         [](auto& p, Part& part) { Fields(p, part); });
  a.template VectorList<3>("path", &d.path, ListSpec{"points", "", "", 4, false},
                           VectorSpec{kAny, "m", "offsets"});
  a.Section("inner", "a section", [&](auto& s) { Fields(s, d.inner); });
  a.Rule("period_s >= 1 / rate_hz", [&] { return PeriodWithinRate(d); });
}

std::string Check(const Demo& d) {
  return ThrownMessage([&] { ValidateFields("Demo", d); });
}

TEST(ValidatingArchive, AcceptsWhatTheDeclarationAllows) {
  EXPECT_NO_THROW(ValidateFields("Demo", Demo{}));
}

TEST(ValidatingArchive, NamesTheConfigTheFieldTheExpectedAndTheFound) {
  Demo d;
  d.rate_hz = -1.0;
  EXPECT_EQ(Check(d), "Demo.rate_hz: expected a finite number > 0 (Hz), found -1");
  d = {};
  d.rate_hz = 1e9;
  EXPECT_EQ(Check(d),
            "Demo.rate_hz: expected a value in [0.1, 10000] Hz (a sample every 10 s at most), "
            "found 1e+09");
  d = {};
  d.period_s = 2.0;
  EXPECT_EQ(Check(d), "Demo.period_s: expected a period of at most 1 s, found 2");
  d = {};
  d.count = 6;
  EXPECT_EQ(Check(d), "Demo.count: expected an integer in [1, 5], found 6");
  d = {};
  d.axis.setZero();
  EXPECT_EQ(Check(d), "Demo.axis: expected a non-zero axis, found 0");
  d = {};
  d.axis.y() = std::nan("");
  EXPECT_EQ(Check(d), "Demo.axis[1]: expected a finite number, found .nan");
  d = {};
  d.shape = static_cast<FootprintShape>(7);
  EXPECT_EQ(Check(d),
            "Demo.shape: expected a footprint, found value 7 [valid: circle, box, circles]");
}

TEST(ValidatingArchive, ChecksListsSectionsAndRules) {
  Demo d;
  d.parts[1].x = 0.0;
  EXPECT_EQ(Check(d), "Demo.parts[1].x: expected a finite number > 0 (m), found 0");
  d = {};
  d.parts.resize(3);
  EXPECT_EQ(Check(d), "Demo.parts: expected at most 2 parts, found 3");
  d = {};
  d.path[0].z() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Check(d), "Demo.path[0][2]: expected a finite number (m), found .inf");
  d = {};
  d.inner.x = -2.0;
  EXPECT_EQ(Check(d), "Demo.inner.x: expected a finite number > 0 (m), found -2");
  d = {};
  d.period_s = 0.05;
  EXPECT_EQ(Check(d), "Demo.period_s: expected period_s >= 1 / rate_hz, found 0.05");
}

TEST(ValidatingArchive, DamperGainsAreDeclaredOnce) {
  DamperGains g;
  EXPECT_NO_THROW(ValidateFields("G", g));
  g.safety_m = 0.0;  // a link may touch: d_s >= 0 by default
  EXPECT_NO_THROW(ValidateFields("G", g));
  g.safety_m = g.influence_m;
  EXPECT_EQ(ThrownMessage([&] { ValidateFields("G", g); }),
            "G.safety_m: expected safety_m < influence_m = 1, found 1");
  g = {};
  g.xi = 0.0;
  EXPECT_EQ(ThrownMessage([&] { ValidateFields("G", g); }),
            "G.xi_mps: expected a finite number > 0 (m/s), found 0");
}

}  // namespace
}  // namespace mm::control
