#include "mm/control/enum_names.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "mm/control/controller.h"
#include "mm/control/footprint.h"
#include "mm/control/qp.h"
#include "mm/control/trajectory.h"

namespace mm::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

enum class Colour { kRed, kGreen, kBlue };
constexpr auto kColourNames =
    MakeEnumNames<Colour>("colour", {{Colour::kRed, "red"}, {Colour::kGreen, "green"}});

TEST(EnumNames, NamesParsesAndListsFromOneTable) {
  static_assert(kColourNames.size() == 2);
  static_assert(kColourNames.ToString(Colour::kGreen) == "green");
  EXPECT_EQ(kColourNames.Parse("red"), Colour::kRed);
  EXPECT_EQ(kColourNames.List(), "[red, green]");
  EXPECT_TRUE(kColourNames.Contains(Colour::kRed));
  EXPECT_FALSE(kColourNames.Contains(Colour::kBlue));
  EXPECT_EQ(kColourNames.ToString(Colour::kBlue), "?");  // not in the table
}

TEST(EnumNames, AnUnknownNameThrowsWithWhatAndTheValidNames) {
  EXPECT_THAT(
      [] { kColourNames.Parse("Red"); },  // names are case-sensitive
      ThrowsMessage<std::invalid_argument>(HasSubstr("unknown colour 'Red'; valid: [red, green]")));
}

// Every value 0..N-1 of the enum has an entry, and the table's order is the enum's.
template <typename E, std::size_t N>
std::string Names(const EnumNames<E, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    const E e = static_cast<E>(i);
    EXPECT_TRUE(table.Contains(e)) << table.what() << " " << i;
    EXPECT_EQ(table.Parse(table.ToString(e)), e) << table.what() << " " << i;
    out += (i ? " " : "") + std::string(table.ToString(e));
  }
  return out;
}

// The names are scenario keys and CSV values: they never change.
TEST(EnumNames, TheControlEnumsKeepTheirShippedNames) {
  EXPECT_EQ(Names(kTaskModeNames), "pose admittance push");
  EXPECT_EQ(Names(kManipulabilityModeNames), "off objective constraint");
  EXPECT_EQ(Names(kFallbackNames),
            "none relaxed_obstacle_rows stop_toward_obstacles zero_command safe_stop back_away");
  EXPECT_EQ(Names(kTrajectoryTypeNames), "line sine figure8 square ellipse spiral rotate point");
  EXPECT_EQ(Names(kFootprintShapeNames), "circle box circles");
  EXPECT_EQ(Names(kQpStatusNames), "optimal infeasible iteration_limit bad_input");
  EXPECT_EQ(ToString(Fallback::kSafeStop), "safe_stop");
  EXPECT_EQ(ToString(FootprintShape::kCircles), "circles");
  EXPECT_EQ(ToString(ManipulabilityMode::kObjective), "objective");
  EXPECT_EQ(ToString(static_cast<Fallback>(17)), "?");
}

}  // namespace
}  // namespace mm::control
