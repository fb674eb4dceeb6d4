// Off-screen rendering with OSMesa: frames are not blank, show the robot and the overlay, and
// rendering leaves the simulation untouched.
#include "mm/sim/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "mm/sim/world.h"

#ifdef MMSIM_HAVE_RENDERER

namespace mm::sim {
namespace {

using ::testing::HasSubstr;

constexpr int kW = 320, kH = 240;

control::Vector9d StartQ() {
  control::Vector9d q0 = control::Vector9d::Zero();
  // The paper's standard home (docs/sources.md §1): the arm up and forward.
  q0.tail<6>() << 0.0, -0.75 * M_PI, -0.5 * M_PI, -0.75 * M_PI, -0.5 * M_PI, 0.5 * M_PI;
  return q0;
}

struct Rgb {
  int r, g, b;
};
Rgb Pixel(const Renderer& r, int x, int y) {
  const auto* p = r.rgb().data() + (static_cast<std::size_t>(y) * r.width() + x) * 3;
  return {p[0], p[1], p[2]};
}

// Pixels whose colour is the Ridgeback's yellow (0.95, 0.75, 0.1) under some shading.
// The Ridgeback's yellow (0.95, 0.75, 0.1) under shading or a highlight; the floor is grey.
bool IsYellow(const Rgb& c) { return c.r > 90 && c.r >= c.g && c.g > 0.5 * c.r && c.r - c.b > 70; }

// With MMSIM_RENDER_DUMP=DIR set, frames are saved as DIR/<name>.ppm to look at.
void Dump(const Renderer& r, const std::string& name) {
  const char* dir = std::getenv("MMSIM_RENDER_DUMP");
  if (dir == nullptr) return;
  std::ofstream out(std::string(dir) + "/" + name + ".ppm", std::ios::binary);
  out << "P6\n" << r.width() << " " << r.height() << "\n255\n";
  out.write(reinterpret_cast<const char*>(r.rgb().data()), static_cast<long>(r.rgb().size()));
}

int CountYellow(const Renderer& r) {
  int n = 0;
  for (int y = 0; y < r.height(); ++y) {
    for (int x = 0; x < r.width(); ++x) {
      const Rgb c = Pixel(r, x, y);
      n += IsYellow(c);
    }
  }
  return n;
}

int CountMagenta(const Renderer& r) {
  int n = 0;
  for (int y = 0; y < r.height(); ++y) {
    for (int x = 0; x < r.width(); ++x) {
      const Rgb c = Pixel(r, x, y);
      n += c.r > 110 && c.b > 90 && c.g < 0.5 * std::min(c.r, c.b);
    }
  }
  return n;
}

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override { world_.Reset(StartQ()); }
  CameraView Camera(const std::string& name) const {
    SceneBounds bounds;
    bounds.lo = Eigen::Vector3d(-0.5, -0.5, 0.0);
    bounds.hi = Eigen::Vector3d(1.5, 0.5, 1.2);
    return ResolveCamera(name, world_.model(), bounds, world_.TrueQ().head<3>(), 4.0 / 3.0);
  }
  World world_{WorldConfig{}};
};

TEST_F(RendererTest, FramesAreNotBlankAndShowTheRobot) {
  Renderer renderer(world_.model(), {kW, kH});
  for (const std::string& camera : CameraPresetNames()) {
    SCOPED_TRACE(camera);
    renderer.Render(world_.data(), Camera(camera), SceneOverlay{});
    Dump(renderer, camera);
    ASSERT_EQ(renderer.rgb().size(), static_cast<std::size_t>(kW * kH * 3));
    // Not one flat colour: most pixels differ from the top-left corner (the background or the
    // far floor), and the image has many distinct colours.
    const Rgb corner = Pixel(renderer, 0, 0);
    int differ = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const Rgb c = Pixel(renderer, x, y);
        differ +=
            std::abs(c.r - corner.r) + std::abs(c.g - corner.g) + std::abs(c.b - corner.b) > 24;
      }
    }
    EXPECT_GT(differ, kW * kH / 5);
    EXPECT_GT(CountYellow(renderer), 200) << "the Ridgeback's yellow chassis is not in view";
  }
}

TEST_F(RendererTest, TheTopViewLooksDownWithXToTheRight) {
  Renderer renderer(world_.model(), {kW, kH});
  renderer.Render(world_.data(), Camera("top"), SceneOverlay{});
  // The chassis (at the origin, the box centre is at x = 0.5) is left of the image centre.
  long sum_x = 0, n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Rgb c = Pixel(renderer, x, y);
      if (IsYellow(c)) {
        sum_x += x;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 200);
  EXPECT_LT(sum_x / n, kW / 2);
}

TEST_F(RendererTest, TheOverlayIsDrawn) {
  Renderer renderer(world_.model(), {kW, kH});
  const CameraView camera = Camera("follow");
  renderer.Render(world_.data(), camera, SceneOverlay{});
  EXPECT_LT(CountMagenta(renderer), 5);

  SceneOverlay overlay;
  const Eigen::Vector3d ee = world_.TrueEePose().p;
  overlay.has_force = true;
  overlay.force_origin = ee;
  overlay.force = Eigen::Vector3d(0.0, 0.0, -40.0);  // a 0.4 m arrow, downwards
  for (int i = 0; i <= 50; ++i)
    overlay.desired_path.push_back(ee + Eigen::Vector3d(0.02 * i, 0, 0));
  overlay.obstacles.push_back(Eigen::Vector3d(2.0, 1.0, 0.3));
  overlay.caption = "t\n|f|";
  overlay.caption_values = "1.00 s\n40 N";
  renderer.Render(world_.data(), camera, overlay);
  Dump(renderer, "overlay");
  EXPECT_GT(CountMagenta(renderer), 30) << "no force arrow";
  EXPECT_EQ(renderer.dropped_geoms(), 0);

  // Noise-sized forces are left out.
  overlay.force = Eigen::Vector3d(0.0, 0.0, -1.0);
  renderer.Render(world_.data(), camera, overlay);
  EXPECT_LT(CountMagenta(renderer), 5);
}

TEST_F(RendererTest, RenderingDoesNotChangeTheSimulation) {
  World plain{WorldConfig{}};
  plain.Reset(StartQ());
  Renderer renderer(world_.model(), {kW, kH});
  control::Vector9d u;
  u << 0.2, 0.1, 0.3, 0.2, -0.2, 0.3, 0.1, 0.2, -0.1;
  for (int k = 0; k < 40; ++k) {
    plain.Measure();
    world_.Measure();
    plain.SetCommand(u);
    world_.SetCommand(u);
    renderer.Render(world_.data(), Camera("follow"), SceneOverlay{});
    plain.Step();
    world_.Step();
  }
  // Bit for bit: same state, same measurements.
  EXPECT_EQ(plain.TrueQ(), world_.TrueQ());
  EXPECT_EQ(plain.TrueQdot(), world_.TrueQdot());
  EXPECT_EQ(plain.Measure().q, world_.Measure().q);
  EXPECT_EQ(plain.Measure().w_ee, world_.Measure().w_ee);
}

TEST_F(RendererTest, RenderersWorkInParallelThreads) {
  std::vector<std::uint8_t> frames[2];
  auto work = [&](int i) {
    Renderer renderer(world_.model(), {kW, kH});
    for (int k = 0; k < 3; ++k) renderer.Render(world_.data(), Camera("fixed"), SceneOverlay{});
    frames[i] = renderer.rgb();
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  ASSERT_EQ(frames[0].size(), static_cast<std::size_t>(kW * kH * 3));
  EXPECT_EQ(frames[0], frames[1]);
}

TEST_F(RendererTest, ModelCamerasAndErrors) {
  Renderer renderer(world_.model(), {kW, kH});
  renderer.Render(world_.data(), Camera("side"), SceneOverlay{});  // an MJCF camera
  Dump(renderer, "side");
  EXPECT_GT(CountYellow(renderer), 200);
  try {
    Camera("nope");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("camera 'nope' not found; available: [fixed, follow, top, "));
    EXPECT_THAT(e.what(), HasSubstr("side"));
  }
  EXPECT_THROW(Renderer(world_.model(), {321, 240}), std::invalid_argument);
  EXPECT_THROW(Renderer(world_.model(), {8, 8}), std::invalid_argument);
}

}  // namespace
}  // namespace mm::sim

#else

// tools/setup.sh installs libosmesa6-dev; a build without it has no renderer to test, and
// that is a set-up failure, not a pass.
TEST(RendererTest, BuiltWithOsMesa) { FAIL() << "built without OSMesa; run tools/setup.sh"; }

#endif  // MMSIM_HAVE_RENDERER
