// The footprint's nearest point to an obstacle, as the dampers measure it, and its outlines.
#include "view/footprint_gap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using mm::control::Footprint;
using mm::control::FootprintShape;

TEST(FootprintGap, CircleIsCentreDistanceMinusBothRadii) {
  Footprint f;  // circle, r_b = 0.5
  const auto g = mm::view::NearestGap(f, Eigen::Vector3d(1.0, 2.0, 0.7),
                                      Eigen::Vector3d(1.0, 4.0, 0.25));
  EXPECT_NEAR(g.gap_m, 2.0 - 0.5 - 0.25, 1e-12);
  EXPECT_NEAR(g.on_footprint.y(), 2.5, 1e-12);
  EXPECT_NEAR(g.on_obstacle.y(), 3.75, 1e-12);
  EXPECT_NEAR(g.on_footprint.x(), 1.0, 1e-12);
}

TEST(FootprintGap, BoxTurnsWithTheBase) {
  Footprint f;
  f.shape = FootprintShape::kBox;
  f.box_size_m = Eigen::Vector2d(2.0, 1.0);  // long along the base's x
  const Eigen::Vector3d obstacle(0.0, 3.0, 0.0);
  // Yaw 0: the box's short side faces +y: 3 - 0.5.
  EXPECT_NEAR(mm::view::NearestGap(f, Eigen::Vector3d::Zero(), obstacle).gap_m, 2.5, 1e-12);
  // Yaw 90 deg: its long side's end faces +y: 3 - 1.
  const auto g = mm::view::NearestGap(f, Eigen::Vector3d(0, 0, M_PI / 2), obstacle);
  EXPECT_NEAR(g.gap_m, 2.0, 1e-12);
  EXPECT_NEAR(g.on_footprint.y(), 1.0, 1e-12);
  EXPECT_NEAR(g.on_obstacle.y(), 3.0, 1e-12);
}

TEST(FootprintGap, CirclesTakeTheNearest) {
  Footprint f;
  f.shape = FootprintShape::kCircles;
  f.circles = {{Eigen::Vector2d(-0.5, 0.0), 0.3}, {Eigen::Vector2d(0.5, 0.0), 0.3}};
  const auto g = mm::view::NearestGap(f, Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0, 0, 0.1));
  EXPECT_NEAR(g.gap_m, 1.5 - 0.3 - 0.1, 1e-12);
}

TEST(FootprintGap, OutlinesLieAtTheOffset) {
  Footprint f;
  const auto rings = mm::view::FootprintOutlines(f, Eigen::Vector3d(1, 1, 0), 0.1, 0.02);
  ASSERT_EQ(rings.size(), 1u);
  for (const auto& p : rings[0]) {
    EXPECT_NEAR((p.head<2>() - Eigen::Vector2d(1, 1)).norm(), 0.6, 1e-12);
    EXPECT_EQ(p.z(), 0.02);
  }
  f.shape = FootprintShape::kBox;
  f.box_size_m = Eigen::Vector2d(2.0, 1.0);
  const auto box = mm::view::FootprintOutlines(f, Eigen::Vector3d::Zero(), 0.2, 0.0);
  ASSERT_EQ(box.size(), 1u);
  for (const auto& p : box[0]) {
    // Every point is 0.2 m from the rectangle.
    const Eigen::Vector2d q = p.head<2>().cwiseAbs() - Eigen::Vector2d(1.0, 0.5);
    EXPECT_NEAR(q.cwiseMax(0.0).norm(), 0.2, 1e-9);
  }
}

}  // namespace
