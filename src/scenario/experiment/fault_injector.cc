#include "mm/scenario/experiment/fault_injector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "scenario/study/unit_uniform.h"

namespace mm::scenario {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Separates the fault streams from the world's, the lidar's and the human's, which are seeded
// from the same scenario seed.
constexpr std::uint64_t kFaultStream = 0x6661756c74730b11ULL;  // "faults" in ASCII, 0x0b11

std::mt19937_64 StreamOf(std::uint64_t seed, std::size_t index) {
  // seed_seq and mt19937_64's seeding are specified exactly by the standard: the same numbers
  // with any library.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(kFaultStream),
                    static_cast<std::uint32_t>(kFaultStream >> 32),
                    static_cast<std::uint32_t>(index)};
  return std::mt19937_64(seq);
}

std::uint64_t Bit(std::size_t i) { return std::uint64_t{1} << i; }

}  // namespace

FaultInjector::FaultInjector(std::vector<FaultSpec> faults, std::uint64_t seed, double influence_m)
    : faults_(std::move(faults)), influence_m_(influence_m) {
  if (faults_.size() > static_cast<std::size_t>(kMaxFaults)) {
    throw std::invalid_argument("FaultInjector: at most " + std::to_string(kMaxFaults) +
                                " faults, got " + std::to_string(faults_.size()));
  }
  streams_.reserve(faults_.size());
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    if (!f.has_type()) {
      throw std::invalid_argument("FaultInjector: fault " + std::to_string(i) +
                                  " has no type (its params hold std::monostate)");
    }
    streams_.push_back(StreamOf(seed, i));
    if (f.If<LidarBlackoutParams>()) blackout_mask_ |= Bit(i);
    if (f.If<LidarGhostsParams>() || f.If<LidarOcclusionParams>()) scan_mask_ |= Bit(i);
    spike_next_t_.push_back(f.t_s);
    spike_stamp_.push_back(kNaN);
  }
}

double FaultInjector::Uniform(int i) { return UnitUniform(streams_[i]); }

void FaultInjector::BeginTick(double t) {
  t_ = t;
  active_ = 0;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].ActiveAt(t)) active_ |= Bit(i);
  }
}

void FaultInjector::ApplyToMeasurement(sim::Measurement* m, control::InputStamps* stamp) {
  if (!delivered_) {  // the first tick: a hold from t = 0 holds this tick's values
    last_q_ = m->q;
    last_w_ = m->w_ee;
    last_base_stamp_ = stamp->base;
    delivered_ = true;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (!(active_ & Bit(i))) continue;
    const FaultSpec& f = faults_[i];
    // The lidar's and the command's faults act elsewhere.
    if (f.If<MocapDropoutParams>()) {
      m->q.head<3>() = last_q_.head<3>();
      stamp->base = last_base_stamp_;
    } else if (const auto* jump = f.If<MocapJumpParams>()) {
      m->q.head<3>() += jump->offset;
    } else if (const auto* freeze = f.If<EncoderFreezeParams>()) {
      m->q[2 + freeze->joint] = last_q_[2 + freeze->joint];
    } else if (const auto* spike = f.If<FtSpikeParams>()) {
      ApplySpike(i, *spike, m);
    } else if (f.If<FtFreezeParams>()) {
      m->w_ee = last_w_;
    } else if (const auto* drift = f.If<FtBiasDriftParams>()) {
      m->w_ee.head<3>() += drift->drift_N_per_s * (t_ - f.t_s);
    }
  }
  last_q_ = m->q;
  last_w_ = m->w_ee;
  last_base_stamp_ = stamp->base;
}

void FaultInjector::ApplySpike(std::size_t i, const FtSpikeParams& spike, sim::Measurement* m) {
  // One FT sample (held by the sensor for the ticks until the next) per spike time.
  if (m->t_ft >= spike_next_t_[i] - 1e-9 && !(m->t_ft == spike_stamp_[i])) {
    spike_stamp_[i] = m->t_ft;
    if (spike.spike_every_s > 0.0) {
      while (spike_next_t_[i] <= m->t_ft + 1e-9) spike_next_t_[i] += spike.spike_every_s;
    } else {
      spike_next_t_[i] = std::numeric_limits<double>::infinity();
    }
  }
  if (m->t_ft == spike_stamp_[i]) m->w_ee.head<3>() += spike.force_N;
}

void FaultInjector::ApplyToScan(const sim::LidarScan& scan, double* ranges) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (!(active_ & Bit(i))) continue;
    const FaultSpec& f = faults_[i];
    if (const auto* occlusion = f.If<LidarOcclusionParams>()) {
      const Eigen::Vector2d& sector = occlusion->sector_rad;
      for (int b = 0; b < scan.num_beams; ++b) {
        const double bearing = scan.angle_min + b * scan.angle_increment;
        if (bearing >= sector[0] && bearing <= sector[1]) ranges[b] = sim::kNoReturn;
      }
    } else if (const auto* ghosts = f.If<LidarGhostsParams>(); ghosts && scan.num_beams > 0) {
      for (int k = 0; k < ghosts->count; ++k) {
        const int beam = std::min(static_cast<int>(Uniform(static_cast<int>(i)) * scan.num_beams),
                                  scan.num_beams - 1);
        const double range = scan.range_min + Uniform(static_cast<int>(i)) * influence_m_;
        ranges[beam] = std::min(range, scan.range_max);
      }
    }
  }
}

bool FaultInjector::DropCommand() {
  bool drop = false;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const auto* p = faults_[i].If<CommandDropParams>();
    if (!(active_ & Bit(i)) || p == nullptr) continue;
    if (Uniform(static_cast<int>(i)) < p->probability) drop = true;
  }
  return drop;
}

int FaultInjector::LatencyTicks(int nominal) {
  int latency = nominal;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const auto* p = faults_[i].If<LatencyJitterParams>();
    if (!(active_ & Bit(i)) || p == nullptr) continue;
    const int n = p->max_ticks;
    latency = 1 + std::min(static_cast<int>(Uniform(static_cast<int>(i)) * n), n - 1);
  }
  return latency;
}

}  // namespace mm::scenario
