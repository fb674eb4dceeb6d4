#include "mm/scenario/output/state_record.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mm::scenario {
namespace {

constexpr char kMagic[8] = {'M', 'M', 'S', 'T', 'A', 'T', 'E', '1'};

// The fixed part of a tick's row after qpos and the mocap poses, in order.
constexpr int kFixedDoubles = 1 + 3 + 3 + 3 + 3 + 3 + 3 + 6 + 8 + 1;

void Put(std::vector<double>* row, const Eigen::Vector3d& v) {
  row->push_back(v.x());
  row->push_back(v.y());
  row->push_back(v.z());
}

void PutOutput(std::vector<double>* row, const control::ControllerOutput& o) {
  for (int i = 0; i < 6; ++i) row->push_back(o.pose_error[i]);
  row->push_back(o.manipulability);
  row->push_back(static_cast<double>(o.qp1_status));
  row->push_back(o.qp1_iterations);
  row->push_back(o.solve_time_s);
  row->push_back(static_cast<double>(o.fallback));
  row->push_back(o.input_faults);
  row->push_back(o.num_obstacle_rows);
  row->push_back(o.min_arm_distance_m);
}

// Reads doubles from a whole file's bytes, naming the file when it ends early.
struct Cursor {
  const std::string& path;
  const std::vector<char>& bytes;
  std::size_t at = 0;
  bool done() const { return at >= bytes.size(); }
  double Next() {
    if (at + sizeof(double) > bytes.size()) {
      throw std::runtime_error(path + ": states record ends inside a tick (truncated?)");
    }
    double v;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  Eigen::Vector3d Vec() {
    const double x = Next(), y = Next();
    return Eigen::Vector3d(x, y, Next());
  }
  int Count(const char* what) {
    const double n = Next();
    if (!(n >= 0.0 && n <= 1e6) || n != static_cast<int>(n)) {
      throw std::runtime_error(path + ": states record: bad " + std::string(what) + " count");
    }
    return static_cast<int>(n);
  }
};

void GetOutput(Cursor* c, control::ControllerOutput* o) {
  for (int i = 0; i < 6; ++i) o->pose_error[i] = c->Next();
  o->manipulability = c->Next();
  o->qp1_status = static_cast<control::QpStatus>(static_cast<int>(c->Next()));
  o->qp1_iterations = static_cast<int>(c->Next());
  o->solve_time_s = c->Next();
  o->fallback = static_cast<control::Fallback>(static_cast<int>(c->Next()));
  o->input_faults = static_cast<unsigned>(c->Next());
  o->num_obstacle_rows = static_cast<int>(c->Next());
  o->min_arm_distance_m = c->Next();
}

}  // namespace

StateRecordWriter::StateRecordWriter(std::string path, const sim::World& world)
    : path_(std::move(path)), tmp_(path_ + ".tmp") {
  const mjModel* m = world.model();
  nq_ = m->nq;
  nmocap_ = m->nmocap;
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(tmp_ + ": cannot write the states record");
  const std::int32_t sizes[2] = {nq_, nmocap_};
  std::fwrite(kMagic, 1, sizeof kMagic, file_);
  std::fwrite(sizes, sizeof sizes[0], 2, file_);
  overlay_.Reserve();
  row_.reserve(static_cast<std::size_t>(nq_ + 7 * nmocap_ + kFixedDoubles) + 4 * 256 + 3 * 2048);
}

StateRecordWriter::~StateRecordWriter() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  std::remove(tmp_.c_str());
}

void StateRecordWriter::Append(const TickView& view, std::uint64_t active_faults) {
  CollectTickOverlay(view, &overlay_);
  const mjData* d = view.world->data();
  row_.clear();
  row_.push_back(view.t);
  row_.insert(row_.end(), d->qpos, d->qpos + nq_);
  row_.insert(row_.end(), d->mocap_pos, d->mocap_pos + 3 * nmocap_);
  row_.insert(row_.end(), d->mocap_quat, d->mocap_quat + 4 * nmocap_);
  Put(&row_, view.world->TrueEePose().p);
  Put(&row_, view.world->TrueQ().head<3>());
  Put(&row_, overlay_.target);
  Put(&row_, overlay_.force);
  Put(&row_, view.input->w_d.head<3>());
  Put(&row_, view.input->q.head<3>());
  PutOutput(&row_, *view.output);
  row_.push_back(static_cast<double>(active_faults));
  row_.push_back(static_cast<double>(overlay_.obstacles.size()));
  for (std::size_t i = 0; i < overlay_.obstacles.size(); ++i) {
    Put(&row_, overlay_.obstacles[i]);
    row_.push_back(overlay_.obstacle_velocities[i].x());
    row_.push_back(overlay_.obstacle_velocities[i].y());
  }
  row_.push_back(static_cast<double>(overlay_.scan_points.size()));
  for (const Eigen::Vector3d& p : overlay_.scan_points) Put(&row_, p);
  std::fwrite(row_.data(), sizeof(double), row_.size(), file_);
}

void StateRecordWriter::Commit() {
  if (file_ == nullptr) return;
  const bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot write the states record");
  }
}

std::uint64_t StateRecordBytesBound(std::uint64_t ticks, int nq, int nmocap, int max_obstacles,
                                    int max_scan_points) {
  // A row: t, qpos, the mocap poses, the fixed part, then each variable part after its count.
  const std::uint64_t doubles = static_cast<std::uint64_t>(nq + 7 * nmocap + kFixedDoubles) +
                                1 + 5 * static_cast<std::uint64_t>(max_obstacles) + 1 +
                                3 * static_cast<std::uint64_t>(max_scan_points);
  return sizeof kMagic + 2 * sizeof(std::int32_t) + ticks * doubles * sizeof(double);
}

std::vector<StateTick> ReadStateRecord(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw std::runtime_error(path + ": cannot read (a run writes it with outputs.states: true)");
  }
  std::vector<char> bytes;
  char chunk[1 << 16];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) {
    bytes.insert(bytes.end(), chunk, chunk + n);
  }
  std::fclose(f);
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw std::runtime_error(path + ": not a states record (expected it to start with MMSTATE1)");
  }
  std::int32_t sizes[2];
  std::memcpy(sizes, bytes.data() + 8, sizeof sizes);
  Cursor c{path, bytes, 16};
  std::vector<StateTick> ticks;
  while (!c.done()) {
    StateTick s;
    s.t = c.Next();
    for (int i = 0; i < sizes[0]; ++i) s.qpos.push_back(c.Next());
    for (int i = 0; i < 3 * sizes[1]; ++i) s.mocap_pos.push_back(c.Next());
    for (int i = 0; i < 4 * sizes[1]; ++i) s.mocap_quat.push_back(c.Next());
    s.ee = c.Vec();
    s.base = c.Vec();
    s.overlay.have_tick = true;
    s.overlay.target = c.Vec();
    s.overlay.force = c.Vec();
    s.desired_force = c.Vec();
    s.base_used = c.Vec();
    GetOutput(&c, &s.output);
    s.active_faults = static_cast<std::uint64_t>(c.Next());
    for (int i = 0, n = c.Count("obstacle"); i < n; ++i) {
      s.overlay.obstacles.push_back(c.Vec());
      const double vx = c.Next();
      s.overlay.obstacle_velocities.emplace_back(vx, c.Next(), 0.0);
    }
    for (int i = 0, n = c.Count("scan point"); i < n; ++i) s.overlay.scan_points.push_back(c.Vec());
    ticks.push_back(std::move(s));
  }
  return ticks;
}

}  // namespace mm::scenario
