// The --script parser: the events it reads and the messages of a bad line (file:line).
#include "view/script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using mm::view::ParseScript;
using mm::view::ScriptEvent;
using Action = ScriptEvent::Action;
using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    ParseScript(text, "s.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Script, ReadsEveryAction) {
  const auto events = ParseScript(
      "# a demo\n0.5 pause\n\n0.5 step 3   # three ticks\n0.5 screenshot a.png\n1 speed max\n"
      "1 resume\n1.5 report\n2 wait 0.25\nend quit\n",
      "s.txt");
  ASSERT_EQ(events.size(), 8u);
  EXPECT_EQ(events[0].action, Action::kPause);
  EXPECT_DOUBLE_EQ(events[0].t_s, 0.5);
  EXPECT_EQ(events[0].line, 2);
  EXPECT_EQ(events[1].action, Action::kStep);
  EXPECT_EQ(events[1].count, 3);
  EXPECT_EQ(events[2].action, Action::kScreenshot);
  EXPECT_EQ(events[2].text, "a.png");
  EXPECT_EQ(events[3].action, Action::kSpeed);
  EXPECT_EQ(events[3].text, "max");
  EXPECT_EQ(events[4].action, Action::kResume);
  EXPECT_EQ(events[5].action, Action::kReport);
  EXPECT_EQ(events[6].action, Action::kWait);
  EXPECT_DOUBLE_EQ(events[6].seconds, 0.25);
  EXPECT_EQ(events[7].action, Action::kQuit);
  EXPECT_EQ(events[7].t_s, mm::view::kAtEnd);
}

TEST(Script, BadLinesNameFileLineAndChoices) {
  EXPECT_THAT(ErrorOf("0 pause\n1 jump\n"),
              AllOf(HasSubstr("s.txt:2:"), HasSubstr("'jump'"), HasSubstr("pause, resume")));
  EXPECT_THAT(ErrorOf("x pause\n"), AllOf(HasSubstr("s.txt:1:"), HasSubstr("'end'")));
  EXPECT_THAT(ErrorOf("-1 pause\n"), HasSubstr("s.txt:1:"));
  EXPECT_THAT(ErrorOf("1 step 0\n"), AllOf(HasSubstr("s.txt:1:"), HasSubstr("whole number")));
  EXPECT_THAT(ErrorOf("1 step 2.5\n"), HasSubstr("whole number"));
  EXPECT_THAT(ErrorOf("1 screenshot\n"), HasSubstr("needs an argument"));
  EXPECT_THAT(ErrorOf("1 quit now\n"), HasSubstr("unexpected 'now'"));
  EXPECT_THAT(ErrorOf("1 speed 3\n"), AllOf(HasSubstr("s.txt:1:"), HasSubstr("1/8")));
  EXPECT_THAT(ErrorOf("2 pause\n1 resume\n"), AllOf(HasSubstr("s.txt:2:"), HasSubstr("before")));
  EXPECT_THAT(ErrorOf("end quit\n1 pause\n"), HasSubstr("s.txt:2:"));
  EXPECT_THAT(ErrorOf("1\n"), HasSubstr("expected TIME ACTION"));
  EXPECT_THAT(ErrorOf("0 pause\n1 overlay rings\n"),
              AllOf(HasSubstr("s.txt:2:"), HasSubstr("'rings'"), HasSubstr("footprint"),
                    HasSubstr("plots")));
}

TEST(Script, DragTakesAPointAndSeconds) {
  const auto events = ParseScript("1 drag -0.9 0.3 0.85 over 1.5\n", "s.txt");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].action, Action::kDrag);
  EXPECT_DOUBLE_EQ(events[0].point[0], -0.9);
  EXPECT_DOUBLE_EQ(events[0].point[2], 0.85);
  EXPECT_DOUBLE_EQ(events[0].seconds, 1.5);
  EXPECT_THAT(ErrorOf("1 drag 1 2 over 1\n"), AllOf(HasSubstr("s.txt:1:"), HasSubstr("X Y Z over S")));
  EXPECT_THAT(ErrorOf("1 drag 1 2 3 in 1\n"), HasSubstr("X Y Z over S"));
  EXPECT_THAT(ErrorOf("1 drag 1 2 3 over -1\n"), HasSubstr("0..3600"));
  EXPECT_THAT(ErrorOf("1 drag 1 2 3 over 1 now\n"), HasSubstr("unexpected 'now'"));
}

TEST(Script, OverlayTakesALayerOrPlots) {
  const auto events = ParseScript("0 overlay footprint\n0 overlay plots\n", "s.txt");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].action, Action::kOverlay);
  EXPECT_EQ(events[0].text, "footprint");
  EXPECT_EQ(events[1].text, "plots");
}

TEST(Script, MissingFileIsNamed) {
  try {
    mm::view::LoadScript("/nonexistent/script.txt");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/script.txt"));
  }
}

}  // namespace
