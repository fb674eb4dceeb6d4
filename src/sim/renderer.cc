#include "mm/sim/renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace mm::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// mjr_makeContext resolves the GL entry points (GLAD) once per process, and OSMesa context
// creation touches Mesa's global state: serialise the set-up and tear-down of contexts so that
// the workers of `mmsim suite --video` can each make their own.
std::mutex& GlSetupMutex() {
  static std::mutex m;
  return m;
}

// Overlay geoms reserved in the abstract scene beyond the model's own.
constexpr int kOverlayGeoms = 6000;
constexpr int kMaxPathSegments = 400;  // per polyline
constexpr double kMinSegment = 0.02;   // m
// Polylines are GL lines: in software GL each extra geom costs a draw call in the colour and the
// shadow pass, and 300 capsules cut the frame rate by 3; lines cost next to nothing.
constexpr int kPathGeom = mjGEOM_LINE;

const float kDesiredRgba[4] = {1.0f, 0.55f, 0.1f, 0.9f};   // orange, as the paper's Fig. 8
const float kActualRgba[4] = {0.15f, 0.45f, 0.95f, 1.0f};  // blue
const float kBaseRgba[4] = {0.05f, 0.2f, 0.6f, 1.0f};      // dark blue
const float kObstacleRgba[4] = {0.1f, 0.1f, 0.1f, 0.45f};  // dark, translucent
const float kPointRgba[4] = {0.95f, 0.1f, 0.1f, 1.0f};     // red
const float kTargetRgba[4] = {0.1f, 0.85f, 0.2f, 0.8f};    // green
const float kForceRgba[4] = {0.9f, 0.1f, 0.8f, 1.0f};      // magenta

}  // namespace

const std::vector<std::string>& CameraPresetNames() {
  static const std::vector<std::string> names = {"fixed", "follow", "top"};
  return names;
}

void SceneBounds::Extend(const Eigen::Vector3d& p) {
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

namespace {

std::string CameraChoices(const mjModel* model) {
  std::string out;
  for (const std::string& n : CameraPresetNames()) out += (out.empty() ? "" : ", ") + n;
  for (int i = 0; model != nullptr && i < model->ncam; ++i) {
    out += std::string(", ") + (model->names + model->name_camadr[i]);
  }
  return out;
}

}  // namespace

void CheckCameraName(const std::string& name, const mjModel* model) {
  const auto& presets = CameraPresetNames();
  if (std::find(presets.begin(), presets.end(), name) != presets.end()) return;
  if (model != nullptr && mj_name2id(model, mjOBJ_CAMERA, name.c_str()) >= 0) return;
  throw std::invalid_argument("camera '" + name + "' not found; available: [" +
                              CameraChoices(model) + "]");
}

CameraView ResolveCamera(const std::string& name, const mjModel* model, const SceneBounds& bounds,
                         const Eigen::Vector3d& base_xy_yaw, double aspect) {
  CheckCameraName(name, model);
  CameraView view;
  const double fovy = model != nullptr ? model->vis.global.fovy : 45.0;
  const double tan_half = std::tan(0.5 * fovy * kPi / 180.0);
  aspect = aspect > 0.0 ? aspect : 4.0 / 3.0;
  const Eigen::Vector3d centre = 0.5 * (bounds.lo + bounds.hi);
  const Eigen::Vector3d half = 0.5 * (bounds.hi - bounds.lo);
  if (name == "fixed") {
    // From the side and a little behind the start, slightly above: the robot drives away
    // from the camera's left to its right along +x in most experiments.
    view.lookat = Eigen::Vector3d(centre.x(), centre.y(), std::max(0.5, 0.6 * bounds.hi.z()));
    view.azimuth = 120.0;
    view.elevation = -22.0;
    const double margin = 1.2;  // m around the box: the robot's body
    const double need_w = (std::max(half.x(), half.y()) + margin) / (tan_half * aspect);
    const double need_h = (half.z() + margin) / tan_half;
    view.distance = std::max({3.5, 1.15 * need_w, need_h});
  } else if (name == "follow") {
    view.lookat = Eigen::Vector3d(base_xy_yaw.x(), base_xy_yaw.y(), 0.8);
    view.azimuth = 120.0;
    view.elevation = -20.0;
    view.distance = 4.2;
  } else if (name == "top") {
    // Straight down, +x to the right and +y up in the image.
    view.lookat = Eigen::Vector3d(centre.x(), centre.y(), 0.0);
    view.azimuth = 90.0;
    view.elevation = -90.0;
    const double margin = 0.8;
    view.distance =
        std::max({3.0, (half.y() + margin) / tan_half, (half.x() + margin) / (tan_half * aspect)}) +
        std::max(0.0, bounds.hi.z());
  } else {
    view.kind = CameraView::Kind::kModel;
    view.model_camera = mj_name2id(model, mjOBJ_CAMERA, name.c_str());
  }
  return view;
}

struct Renderer::Impl {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> osmesa_buffer;  // the default framebuffer; MuJoCo draws off-screen
  mjModel* model = nullptr;
  mjData* data = nullptr;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjvPerturb perturb;
  mjrContext context;
  bool scene_made = false, context_made = false;
  int model_geoms = 0;

  void MakeCurrent(int width, int height) {
    if (!OSMesaMakeCurrent(osmesa, osmesa_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
    }
  }

  mjvGeom* NewGeom(int* dropped) {
    if (scene.ngeom >= scene.maxgeom) {
      ++*dropped;
      return nullptr;
    }
    return &scene.geoms[scene.ngeom++];
  }

  void AddConnector(int type, double width, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const float rgba[4], int* dropped) {
    if ((b - a).norm() < 1e-6) return;
    mjvGeom* g = NewGeom(dropped);
    if (g == nullptr) return;
    mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(g, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    g->category = mjCAT_DECOR;
    g->emission = 0.3f;
  }

  // Segments at least kMinSegment long, at most kMaxPathSegments of them; width in pixels.
  void AddPolyline(const std::vector<Eigen::Vector3d>& points, double width, const float rgba[4],
                   int* dropped) {
    if (points.size() < 2) return;
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
    const double min_segment = std::max(kMinSegment, length / kMaxPathSegments);
    std::size_t prev = 0;
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (i + 1 < points.size() && (points[i] - points[prev]).norm() < min_segment) continue;
      AddConnector(kPathGeom, width, points[prev], points[i], rgba, dropped);
      prev = i;
    }
  }

  void AddShape(int type, const Eigen::Vector3d& size, const Eigen::Vector3d& pos,
                const float rgba[4], int* dropped) {
    mjvGeom* g = NewGeom(dropped);
    if (g == nullptr) return;
    const mjtNum s[3] = {size.x(), size.y(), size.z()};
    const mjtNum p[3] = {pos.x(), pos.y(), pos.z()};
    const mjtNum identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    mjv_initGeom(g, type, s, p, identity, rgba);
    g->category = mjCAT_DECOR;
    g->emission = 0.2f;
  }
};

Renderer::Renderer(const mjModel* model, const RendererConfig& config)
    : impl_(std::make_unique<Impl>()), config_(config) {
  if (model == nullptr) throw std::invalid_argument("renderer: null model");
  if (config_.width < 16 || config_.height < 16 || config_.width > 4096 || config_.height > 4096 ||
      config_.width % 2 != 0 || config_.height % 2 != 0) {
    throw std::invalid_argument("renderer: size " + std::to_string(config_.width) + "x" +
                                std::to_string(config_.height) +
                                ": expected even width and height in 16..4096");
  }
  if (config_.shadow_size < 64 || config_.shadow_size > 8192) {
    throw std::invalid_argument("renderer: shadow_size " + std::to_string(config_.shadow_size) +
                                ": expected 64..8192");
  }
  if (config_.samples < 0 || config_.samples > 16) {
    throw std::invalid_argument("renderer: samples " + std::to_string(config_.samples) +
                                ": expected 0..16");
  }
  Impl& im = *impl_;
  // A private copy: the off-screen buffer's size comes from vis.global.off* (there is no
  // mjr_resizeOffscreen in 2.2.2), and the caller's model stays untouched.
  im.model = mj_copyModel(nullptr, model);
  im.model->vis.global.offwidth = config_.width;
  im.model->vis.global.offheight = config_.height;
  im.model->vis.quality.offsamples = config_.samples;
  im.model->vis.quality.shadowsize = config_.shadow_size;
  im.data = mj_makeData(im.model);
  im.model_geoms = model->ngeom;
  rgb_.resize(static_cast<std::size_t>(config_.width) * config_.height * 3);
  bottom_up_.resize(rgb_.size());
  im.osmesa_buffer.resize(static_cast<std::size_t>(config_.width) * config_.height * 4);

  mjv_defaultScene(&im.scene);
  mjv_defaultOption(&im.option);
  mjv_defaultCamera(&im.camera);
  mjv_defaultPerturb(&im.perturb);
  mjr_defaultContext(&im.context);

  std::lock_guard<std::mutex> lock(GlSetupMutex());
  im.osmesa = OSMesaCreateContextExt(GL_RGBA, 24, 8, 8, nullptr);
  if (im.osmesa == nullptr) {
    throw std::runtime_error("renderer: OSMesaCreateContextExt failed (is libosmesa6 installed?)");
  }
  im.MakeCurrent(config_.width, config_.height);
  mjv_makeScene(im.model, &im.scene, model->ngeom + kOverlayGeoms);
  im.scene_made = true;
  const int font = config_.height >= 1000  ? mjFONTSCALE_200
                   : config_.height >= 600 ? mjFONTSCALE_150
                                           : mjFONTSCALE_100;
  mjr_makeContext(im.model, &im.context, font);
  im.context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &im.context);
  if (im.context.currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error("renderer: MuJoCo could not make the off-screen framebuffer");
  }
  const int error = mjr_getError();
  if (error != 0) {
    throw std::runtime_error("renderer: OpenGL error " + std::to_string(error) +
                             " while making the rendering context");
  }
}

Renderer::~Renderer() {
  if (!impl_) return;
  Impl& im = *impl_;
  std::lock_guard<std::mutex> lock(GlSetupMutex());
  if (im.osmesa != nullptr) {
    OSMesaMakeCurrent(im.osmesa, im.osmesa_buffer.data(), GL_UNSIGNED_BYTE, config_.width,
                      config_.height);
  }
  if (im.context_made) mjr_freeContext(&im.context);
  if (im.scene_made) mjv_freeScene(&im.scene);
  if (im.osmesa != nullptr) OSMesaDestroyContext(im.osmesa);
  if (im.data != nullptr) mj_deleteData(im.data);
  if (im.model != nullptr) mj_deleteModel(im.model);
}

void Renderer::Render(const mjData* data, const CameraView& camera, const SceneOverlay& overlay) {
  Impl& im = *impl_;
  im.MakeCurrent(config_.width, config_.height);
  mjr_setBuffer(mjFB_OFFSCREEN, &im.context);
  // mjv_updateScene takes a non-const mjData: give it our own copy of the state.
  mj_copyData(im.data, im.model, data);

  if (camera.kind == CameraView::Kind::kModel) {
    im.camera.type = mjCAMERA_FIXED;
    im.camera.fixedcamid = camera.model_camera;
  } else {
    im.camera.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) im.camera.lookat[i] = camera.lookat[i];
    im.camera.distance = camera.distance;
    im.camera.azimuth = camera.azimuth;
    im.camera.elevation = camera.elevation;
  }
  mjv_updateScene(im.model, im.data, &im.option, &im.perturb, &im.camera, mjCAT_ALL, &im.scene);
  im.scene.flags[mjRND_SHADOW] = config_.shadows ? 1 : 0;
  im.scene.flags[mjRND_REFLECTION] = config_.reflections ? 1 : 0;

  dropped_ = 0;
  const double px = std::max(1.0, config_.height / 360.0);  // line widths scale with the image
  im.AddPolyline(overlay.desired_path, 4 * px, kDesiredRgba, &dropped_);
  im.AddPolyline(overlay.actual_path, 2 * px, kActualRgba, &dropped_);
  im.AddPolyline(overlay.base_path, 3 * px, kBaseRgba, &dropped_);
  for (const Eigen::Vector3d& c : overlay.obstacles) {
    // A thin disc on the floor, radius r: the circle the controller keeps the base away from.
    im.AddShape(mjGEOM_CYLINDER, Eigen::Vector3d(std::max(c.z(), 0.01), 0.0, 0.004),
                Eigen::Vector3d(c.x(), c.y(), 0.006), kObstacleRgba, &dropped_);
  }
  for (const Eigen::Vector3d& p : overlay.points) {
    im.AddShape(mjGEOM_SPHERE, Eigen::Vector3d::Constant(0.015), p, kPointRgba, &dropped_);
  }
  if (overlay.has_target) {
    im.AddShape(mjGEOM_SPHERE, Eigen::Vector3d::Constant(0.025), overlay.target, kTargetRgba,
                &dropped_);
  }
  if (overlay.has_force && overlay.force.norm() >= overlay.min_force) {
    im.AddConnector(mjGEOM_ARROW, 0.02, overlay.force_origin,
                    overlay.force_origin + overlay.force_scale * overlay.force, kForceRgba,
                    &dropped_);
  }

  for (const SceneOverlay::Line& l : overlay.lines) {
    im.AddPolyline(l.points, l.width_px * px, l.rgba.data(), &dropped_);
  }
  for (const SceneOverlay::Arrow& a : overlay.arrows) {
    im.AddConnector(mjGEOM_ARROW, a.width_m, a.from, a.to, a.rgba.data(), &dropped_);
  }
  for (const SceneOverlay::Ball& b : overlay.balls) {
    im.AddShape(mjGEOM_SPHERE, Eigen::Vector3d::Constant(b.radius_m), b.p, b.rgba.data(),
                &dropped_);
  }

  const mjrRect viewport = {0, 0, config_.width, config_.height};
  mjr_render(viewport, &im.scene, &im.context);
  for (const SceneOverlay::Figure& f : overlay.figures) {
    mjr_figure(mjrRect{f.left, f.bottom, f.width, f.height}, f.figure, &im.context);
  }
  if (!overlay.caption.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.caption.c_str(),
                overlay.caption_values.empty() ? nullptr : overlay.caption_values.c_str(),
                &im.context);
  }
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &im.context);
  // OpenGL returns rows bottom-up; videos and images want them top-down.
  const std::size_t row = static_cast<std::size_t>(config_.width) * 3;
  for (int y = 0; y < config_.height; ++y) {
    std::memcpy(rgb_.data() + static_cast<std::size_t>(y) * row,
                bottom_up_.data() + static_cast<std::size_t>(config_.height - 1 - y) * row, row);
  }
}

}  // namespace mm::sim
