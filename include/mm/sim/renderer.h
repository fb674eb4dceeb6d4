// Off-screen rendering of a World with OSMesa (software OpenGL, no display): MuJoCo's own
// renderer draws the robot and the scene; an overlay adds what the experiments are about (the
// desired EE path, the EE's trail, the obstacle circles the controller used, lidar returns, the
// contact force as an arrow, a caption).
//
// Read-only by construction: Render() copies the given mjData into the renderer's own mjData
// before mjv_updateScene (which takes a non-const mjData), so rendering cannot change a run.
//
// Only built when CMake finds libOSMesa (MMSIM_HAVE_RENDERER). The binary links -lOSMesa and
// no other GL library: MuJoCo's GLAD loader finds OSMesaGetProcAddress at run time (docs/sources.md
// §4).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mm::sim {

struct RendererConfig {
  int width = 640;   ///< pixels, even, 16..4096 (H.264 in yuv420p needs even sizes)
  int height = 480;  ///< pixels, even, 16..4096
  int samples = 4;   ///< multisampling (anti-aliasing); 0 switches it off
  bool shadows = true;
  int shadow_size = 2048;    ///< shadow map texels a side (MuJoCo's 4096 halves the frame rate)
  bool reflections = false;  ///< the floor's faint reflection doubles the render cost
};

/// Where the camera looks from. kFree: an orbiting camera (lookat, distance, azimuth,
/// elevation, MuJoCo's conventions, degrees); kModel: a camera of the MJCF, by id.
struct CameraView {
  enum class Kind { kFree, kModel };
  Kind kind = Kind::kFree;
  Eigen::Vector3d lookat = Eigen::Vector3d(0.0, 0.0, 0.7);  ///< m, world frame
  double distance = 4.0;                                    ///< m
  double azimuth = 135.0;    ///< deg, about world z; 90 looks along +y
  double elevation = -25.0;  ///< deg; -90 looks straight down
  int model_camera = -1;     ///< kModel: the mjModel camera id
};

/// The camera presets of `mmsim run --camera`:
///   "fixed"  an overview that does not move, framing `bounds` (the desired path, the base's
///            start, the obstacles);
///   "follow" looks at the base from behind-left and moves with it;
///   "top"    straight down onto `bounds` (the slalom course).
/// Any camera defined in the MJCF can be chosen by its name as well.
const std::vector<std::string>& CameraPresetNames();

/// Axis-aligned box of what a camera should frame, world frame (m).
struct SceneBounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-1.0);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(1.0);
  void Extend(const Eigen::Vector3d& p);  ///< grows the box to hold p
};

/// The camera `name` at this moment. base_xy_yaw: the base pose (m, m, rad); aspect: image
/// width / height (the presets frame `bounds` for it). Throws std::invalid_argument listing the
/// presets and the model's cameras for an unknown name.
CameraView ResolveCamera(const std::string& name, const mjModel* model, const SceneBounds& bounds,
                         const Eigen::Vector3d& base_xy_yaw, double aspect);

/// Throws std::invalid_argument (as ResolveCamera) unless `name` is a preset or a model camera.
void CheckCameraName(const std::string& name, const mjModel* model);

/// Extra things drawn into the scene, all in the world frame (m).
struct SceneOverlay {
  std::vector<Eigen::Vector3d> desired_path;  ///< polyline (light grey-orange tube)
  std::vector<Eigen::Vector3d> actual_path;   ///< polyline of the EE so far (blue tube)
  std::vector<Eigen::Vector3d> base_path;     ///< polyline of the base so far (on the floor)
  /// Circles (x, y, r) on the floor: the obstacles the controller used this tick.
  std::vector<Eigen::Vector3d> obstacles;
  std::vector<Eigen::Vector3d> points;  ///< lidar returns (small red spheres)
  bool has_target = false;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< desired EE position (green sphere)
  bool has_force = false;
  Eigen::Vector3d force_origin = Eigen::Vector3d::Zero();  ///< m, where the arrow starts
  Eigen::Vector3d force = Eigen::Vector3d::Zero();         ///< N, drawn at force_scale m/N
  double force_scale = 0.01;                               ///< m per N (40 N: a 0.4 m arrow)
  double min_force = 2.0;      ///< N; smaller forces (sensor noise) are not drawn
  /// Further shapes, each in its own colour (RGBA in 0..1): the viewer's overlays.
  struct Line {
    std::vector<Eigen::Vector3d> points;  ///< a polyline
    std::array<float, 4> rgba{};
    double width_px = 2.0;
  };
  struct Arrow {
    Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
    std::array<float, 4> rgba{};
    double width_m = 0.02;
  };
  struct Ball {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double radius_m = 0.02;
    std::array<float, 4> rgba{};
  };
  std::vector<Line> lines;
  std::vector<Arrow> arrows;
  std::vector<Ball> balls;
  /// 2-D plots drawn over the picture after the scene, each in its rectangle (pixels, from
  /// the bottom left). Not owned; mjr_figure takes them non-const.
  struct Figure {
    mjvFigure* figure = nullptr;
    int left = 0, bottom = 0, width = 0, height = 0;
  };
  std::vector<Figure> figures;
  std::string caption;         ///< top-left text, lines separated by '\n' ("" for none)
  std::string caption_values;  ///< its right-hand column, lines matching `caption`
};

/// One OSMesa context, one MuJoCo GL context, one abstract scene. Not thread-safe; a Renderer
/// must be used from the thread that created it (its GL context is made current there).
/// Different Renderers can work in different threads at the same time.
class Renderer {
 public:
  /// Copies `model` (its off-screen size and multisampling are set from config) and creates
  /// the GL contexts. Throws std::invalid_argument for a bad size and std::runtime_error if
  /// OSMesa or MuJoCo cannot make the off-screen buffer.
  Renderer(const mjModel* model, const RendererConfig& config);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `data` (of a model with the same structure as the one given at construction) as
  /// seen from `camera`, with `overlay`. Does not modify `data`.
  void Render(const mjData* data, const CameraView& camera, const SceneOverlay& overlay);

  /// The last frame, RGB, 3 bytes a pixel, rows top-down (image order, ready for a video).
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }
  int width() const { return config_.width; }
  int height() const { return config_.height; }
  /// Overlay geoms dropped in the last Render because the scene was full (0 normally).
  int dropped_geoms() const { return dropped_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RendererConfig config_;
  std::vector<std::uint8_t> rgb_;
  std::vector<std::uint8_t> bottom_up_;
  int dropped_ = 0;
};

}  // namespace mm::sim
