#include "video_observer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <regex>
#include <stdexcept>

#include "mm/control/kinematics.h"
#include "mm/control/robot_model.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/experiment/run_configs.h"
#include "mm/sim/video.h"
#include "mm/sim/world.h"
#include "progress.h"
#ifdef MMSIM_HAVE_RENDERER
#include "mm/sim/renderer.h"
#endif

namespace mm::cli {
namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The trail keeps a point only when it has moved this far (m): bounded geoms per frame.
constexpr double kTrailStep = 0.01;

void AppendTrail(std::vector<Eigen::Vector3d>* trail, const Eigen::Vector3d& p) {
  if (trail->empty() || (trail->back() - p).norm() >= kTrailStep) trail->push_back(p);
}

}  // namespace

std::string DescribeLook(const VideoOptions& options) {
  return options.quality + ": " + (options.shadows ? "shadows" : "no shadows") + ", " +
         (options.samples > 0 ? std::to_string(options.samples) + "x anti-aliasing"
                              : std::string("no anti-aliasing"));
}

void ParseSize(const std::string& text, int* width, int* height) {
  static const std::regex re("([0-9]{1,5})x([0-9]{1,5})");
  std::smatch m;
  if (!std::regex_match(text, m, re)) {
    throw std::invalid_argument("--size " + text + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  }
  *width = std::stoi(m[1]);
  *height = std::stoi(m[2]);
  if (*width < 16 || *height < 16 || *width > 4096 || *height > 4096 || *width % 2 != 0 ||
      *height % 2 != 0) {
    throw std::invalid_argument("--size " + text +
                                ": expected an even width and height in 16..4096");
  }
}

void CheckVideoSupport() {
#ifndef MMSIM_HAVE_RENDERER
  throw std::runtime_error(
      "--video: this mmsim was built without OSMesa (install libosmesa6-dev and rebuild)");
#endif
  if (sim::FindExecutable("ffmpeg").empty()) {
    throw std::runtime_error(
        "--video: ffmpeg not found on PATH; install it (e.g. apt-get install ffmpeg) or leave out "
        "--video");
  }
}

VideoObserver::VideoObserver(VideoOptions options) : options_(std::move(options)) {}
VideoObserver::~VideoObserver() = default;

#ifdef MMSIM_HAVE_RENDERER

void CheckCamera(const std::string& camera, const scenario::Scenario& scenario) {
  const sim::World world = scenario::MakeWorld(scenario);  // the run's model and its cameras
  sim::CheckCameraName(camera, world.model());
}

void VideoObserver::OnStart(const scenario::Scenario& scenario, const sim::World& world) {
  world_ = &world;
  name_ = scenario.name;
  dt_ = scenario::ControlPeriodS(scenario);
  total_frames_ = static_cast<long>(std::ceil(scenario.duration_s * options_.fps - 1e-9));

  // The whole desired path, as the runner builds it: relative to the EE's start pose.
  const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  control::KinematicsData kin;
  control::ComputeKinematics(model, world.TrueQ(), &kin);
  const control::Trajectory trajectory(scenario.task.trajectory, kin.X_WE);
  // All of it, also when a short run (--set duration_s=...) covers only its start.
  const double path_s = std::max(scenario.duration_s, trajectory.total_duration_s());
  const int samples = std::clamp(static_cast<int>(path_s / 0.02), 2, 1500);
  for (int i = 0; i <= samples; ++i) {
    desired_path_.push_back(trajectory.Evaluate(path_s * i / samples).pose.p);
  }

  // What the fixed and top cameras frame: the path, the base, the scene's objects, the goal.
  bounds_lo_ = bounds_hi_ = desired_path_.front();
  auto extend = [&](const Eigen::Vector3d& p) {
    bounds_lo_ = bounds_lo_.cwiseMin(p);
    bounds_hi_ = bounds_hi_.cwiseMax(p);
  };
  for (const auto& p : desired_path_) extend(p);
  const Eigen::Vector3d base = world.TrueQ().head<3>();
  extend(Eigen::Vector3d(base.x(), base.y(), 0.0));
  const auto [scene_lo, scene_hi] = world.SceneExtent(2.0);
  if ((scene_lo.array() <= scene_hi.array()).all()) {
    extend(scene_lo);
    extend(scene_hi);
  }
  if (scenario.task.mode == control::TaskMode::kPush) {
    const Eigen::Vector2d goal = scenario.controller.push.goal_xy_m;
    extend(Eigen::Vector3d(goal.x(), goal.y(), 0.0));
  }

  sim::RendererConfig config;
  config.width = options_.width;
  config.height = options_.height;
  config.samples = options_.samples;
  config.shadows = options_.shadows;
  config.shadow_size = options_.shadow_size;
  renderer_ = std::make_unique<sim::Renderer>(world.model(), config);
  tick_.Reserve();
  sim::VideoConfig video;
  video.path = options_.path;
  video.width = options_.width;
  video.height = options_.height;
  video.fps = options_.fps;
  video.threads = options_.encoder_threads;
  writer_ = std::make_unique<sim::VideoWriter>(video);
}

void VideoObserver::OnTick(const scenario::TickView& view) {
  view::CollectTickOverlay(view, &tick_);
  // Frame k at t_k = k / fps, from the tick nearest to it.
  while (frames_ < total_frames_ && frames_ / options_.fps < view.t + 0.5 * dt_) {
    RenderFrame(frames_ / options_.fps);
  }
}

void VideoObserver::OnFinish() {
  if (!writer_) return;
  // Frames after the last tick show the final state.
  while (frames_ < total_frames_) RenderFrame(frames_ / options_.fps);
  const auto start = Clock::now();
  writer_->Close();
  encode_s_ += SecondsSince(start);
}

void VideoObserver::RenderFrame(double t) {
  const Eigen::Vector3d ee = world_->TrueEePose().p;
  const Eigen::Vector3d base = world_->TrueQ().head<3>();
  AppendTrail(&ee_trail_, ee);
  AppendTrail(&base_trail_, Eigen::Vector3d(base.x(), base.y(), 0.012));

  sim::SceneOverlay overlay;
  overlay.desired_path = desired_path_;
  overlay.actual_path = ee_trail_;
  overlay.actual_path.push_back(ee);
  overlay.base_path = base_trail_;
  overlay.obstacles = tick_.obstacles;
  overlay.points = tick_.scan_points;
  overlay.has_target = tick_.have_tick;
  overlay.target = tick_.target;
  overlay.has_force = tick_.have_tick;
  overlay.force_origin = ee;
  overlay.force = tick_.force;
  overlay.caption = name_ + "\nt\n|f|";
  overlay.caption_values = "\n" + Format("%.2f s", t) + "\n" + Format("%.1f N", tick_.force.norm());

  sim::SceneBounds bounds;
  bounds.lo = bounds_lo_;
  bounds.hi = bounds_hi_;
  const sim::CameraView camera =
      sim::ResolveCamera(options_.camera, world_->model(), bounds, base,
                         static_cast<double>(options_.width) / options_.height);
  auto start = Clock::now();
  renderer_->Render(world_->data(), camera, overlay);
  render_s_ += SecondsSince(start);
  start = Clock::now();
  writer_->AddFrame(renderer_->rgb().data());
  encode_s_ += SecondsSince(start);
  ++frames_;
}

#else  // no renderer in this build: CheckVideoSupport() refuses --video before any run

void CheckCamera(const std::string&, const scenario::Scenario&) { CheckVideoSupport(); }
void VideoObserver::OnStart(const scenario::Scenario&, const sim::World&) { CheckVideoSupport(); }
void VideoObserver::OnTick(const scenario::TickView&) {}
void VideoObserver::OnFinish() {}
void VideoObserver::RenderFrame(double) {}

#endif  // MMSIM_HAVE_RENDERER

}  // namespace mm::cli
