// FaultInjector: each fault type does what faults.h says, only inside its interval, and the
// draws repeat for a seed.
#include "mm/scenario/experiment/fault_injector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/thrown_message.h"

namespace mm::scenario {
namespace {

constexpr double kDt = 0.008;

// A fault of `type` with its default parameters.
FaultSpec Fault(FaultType type, double t_s, double duration_s) {
  FaultSpec f;
  f.params = DefaultParams(type);
  f.t_s = t_s;
  f.duration_s = duration_s;
  return f;
}

// kWindow's interval with `params`.
template <typename P>
FaultSpec InWindow(P params) {
  return MakeFault(params, 0.08, 0.08);
}

// A measurement at tick k whose every value changes from tick to tick.
sim::Measurement MeasurementAt(int k) {
  sim::Measurement m;
  m.t = k * kDt;
  for (int i = 0; i < 9; ++i) m.q[i] = 0.1 * i + 0.01 * k;
  for (int i = 0; i < 6; ++i) m.w_ee[i] = i + 0.5 * k;
  m.t_ft = 0.01 * std::floor(m.t / 0.01 + 1e-9);  // 100 Hz, held
  return m;
}

control::InputStamps StampsOf(const sim::Measurement& m) {
  control::InputStamps s;
  s.base = s.joints = m.t;
  s.wrench = m.t_ft;
  return s;
}

struct Seen {
  sim::Measurement m;
  control::InputStamps stamp;
  std::uint64_t active = 0;
};

// Ticks 0 .. n-1 through the injector.
std::vector<Seen> RunTicks(FaultInjector* f, int n) {
  std::vector<Seen> out;
  for (int k = 0; k < n; ++k) {
    Seen s;
    s.m = MeasurementAt(k);
    s.stamp = StampsOf(s.m);
    f->BeginTick(s.m.t);
    f->ApplyToMeasurement(&s.m, &s.stamp);
    s.active = f->active();
    out.push_back(s);
  }
  return out;
}

// Ticks 10 .. 19 (t = 0.08 .. 0.152 s) are inside [0.08, 0.16).
const FaultSpec kWindow = Fault(FaultType::kMocapDropout, 0.08, 0.08);

TEST(FaultInjector, ActiveMaskByListIndex) {
  FaultInjector f(
      {Fault(FaultType::kFtFreeze, 0.08, 0.08), Fault(FaultType::kMocapJump, 0.12, 1.0)}, 1, 1.0);
  const std::vector<Seen> seen = RunTicks(&f, 30);
  EXPECT_EQ(seen[9].active, 0u);
  EXPECT_EQ(seen[10].active, 1u);
  EXPECT_EQ(seen[15].active, 3u);
  EXPECT_EQ(seen[20].active, 2u);
}

TEST(FaultInjector, MocapDropoutHoldsThePoseAndItsStamp) {
  FaultInjector f({kWindow}, 1, 1.0);
  const std::vector<Seen> seen = RunTicks(&f, 30);
  for (int k = 0; k < 30; ++k) {
    const sim::Measurement truth = MeasurementAt(k);
    const int held = k >= 10 && k < 20 ? 9 : k;
    EXPECT_EQ(seen[k].m.q.head<3>(), MeasurementAt(held).q.head<3>()) << k;
    EXPECT_EQ(seen[k].stamp.base, held * kDt) << k;
    EXPECT_EQ(seen[k].m.q.tail<6>(), truth.q.tail<6>()) << k;
    EXPECT_EQ(seen[k].stamp.joints, truth.t) << k;
    EXPECT_EQ(seen[k].m.w_ee, truth.w_ee) << k;
  }
}

TEST(FaultInjector, MocapJumpAddsTheOffsetWithAFreshStamp) {
  const Eigen::Vector3d offset(0.2, -0.1, 0.05);
  FaultInjector f({InWindow(MocapJumpParams{offset})}, 1, 1.0);
  const std::vector<Seen> seen = RunTicks(&f, 30);
  for (int k = 0; k < 30; ++k) {
    const sim::Measurement truth = MeasurementAt(k);
    const Eigen::Vector3d expected =
        truth.q.head<3>() + (k >= 10 && k < 20 ? offset : Eigen::Vector3d::Zero());
    EXPECT_TRUE(seen[k].m.q.head<3>().isApprox(expected, 1e-15)) << k;
    EXPECT_EQ(seen[k].stamp.base, truth.t) << k;
  }
}

TEST(FaultInjector, EncoderFreezeHoldsOneJoint) {
  FaultInjector f({InWindow(EncoderFreezeParams{3})}, 1, 1.0);  // q[5]
  const std::vector<Seen> seen = RunTicks(&f, 30);
  for (int k = 0; k < 30; ++k) {
    const sim::Measurement truth = MeasurementAt(k);
    for (int i = 0; i < 9; ++i) {
      const bool held = i == 5 && k >= 10 && k < 20;
      EXPECT_EQ(seen[k].m.q[i], held ? MeasurementAt(9).q[i] : truth.q[i]) << k << " " << i;
    }
    EXPECT_EQ(seen[k].stamp.joints, truth.t) << k;
  }
}

TEST(FaultInjector, FtFreezeHoldsTheWrenchNotItsStamp) {
  FaultInjector f({InWindow(FtFreezeParams{})}, 1, 1.0);
  const std::vector<Seen> seen = RunTicks(&f, 30);
  for (int k = 0; k < 30; ++k) {
    const sim::Measurement truth = MeasurementAt(k);
    EXPECT_EQ(seen[k].m.w_ee, (k >= 10 && k < 20 ? MeasurementAt(9) : truth).w_ee) << k;
    EXPECT_EQ(seen[k].stamp.wrench, truth.t_ft) << k;
  }
}

TEST(FaultInjector, FtBiasDriftGrowsWhileActiveAndIsGoneAfter) {
  const FaultSpec drift = InWindow(FtBiasDriftParams{Eigen::Vector3d(1.0, 0.0, -10.0)});
  FaultInjector f({drift}, 1, 1.0);
  const std::vector<Seen> seen = RunTicks(&f, 30);
  for (int k = 0; k < 30; ++k) {
    const sim::Measurement truth = MeasurementAt(k);
    const double dt = k >= 10 && k < 20 ? truth.t - drift.t_s : 0.0;
    EXPECT_NEAR(seen[k].m.w_ee[0], truth.w_ee[0] + dt, 1e-12) << k;
    EXPECT_NEAR(seen[k].m.w_ee[2], truth.w_ee[2] - 10.0 * dt, 1e-12) << k;
    EXPECT_EQ(seen[k].m.w_ee.tail<3>(), truth.w_ee.tail<3>()) << k;
  }
}

TEST(FaultInjector, FtSpikeOnSingleSamples) {
  // Samples 0.05 .. 0.14, spiked at 0.05, 0.09, 0.13.
  const FaultSpec spike =
      MakeFault(FtSpikeParams{Eigen::Vector3d(0.0, 0.0, -50.0), 0.04}, 0.05, 0.1);
  FaultInjector f({spike}, 1, 1.0);
  const std::vector<Seen> seen = RunTicks(&f, 40);
  std::vector<double> spiked;  // the FT stamps that carried the spike
  for (int k = 0; k < 40; ++k) {
    const sim::Measurement truth = MeasurementAt(k);
    const double dz = seen[k].m.w_ee[2] - truth.w_ee[2];
    if (dz == 0.0) continue;
    EXPECT_EQ(dz, -50.0) << k;
    EXPECT_TRUE(spike.ActiveAt(truth.t)) << k;
    if (spiked.empty() || spiked.back() != truth.t_ft) spiked.push_back(truth.t_ft);
  }
  ASSERT_EQ(spiked.size(), 3u);
  EXPECT_NEAR(spiked[0], 0.05, 1e-12);
  EXPECT_NEAR(spiked[1], 0.09, 1e-12);
  EXPECT_NEAR(spiked[2], 0.13, 1e-12);
}

TEST(FaultInjector, FtSpikeOnceWithoutPeriod) {
  FaultSpec spike = Fault(FaultType::kFtSpike, 0.05, 1.0);
  FaultInjector f({spike}, 1, 1.0);
  const std::vector<Seen> seen = RunTicks(&f, 100);
  int ticks = 0;
  for (int k = 0; k < 100; ++k) ticks += seen[k].m.w_ee[2] != MeasurementAt(k).w_ee[2];
  EXPECT_GE(ticks, 1);  // one sample, held for one or two 8 ms ticks
  EXPECT_LE(ticks, 2);
}

sim::LidarScan Scan() {
  sim::LidarScan s;
  s.num_beams = 1081;
  s.angle_min = -0.75 * M_PI;
  s.angle_increment = 1.5 * M_PI / 1080;
  s.range_min = 0.06;
  s.range_max = 10.0;
  s.ranges.assign(1081, 5.0);
  return s;
}

TEST(FaultInjector, LidarBlackoutOnlyInside) {
  FaultInjector f({InWindow(LidarBlackoutParams{})}, 1, 1.0);
  f.BeginTick(0.072);
  EXPECT_FALSE(f.LidarBlackout());
  f.BeginTick(0.08);
  EXPECT_TRUE(f.LidarBlackout());
  EXPECT_FALSE(f.AltersScan());
  f.BeginTick(0.16);
  EXPECT_FALSE(f.LidarBlackout());
}

TEST(FaultInjector, LidarOcclusionBlanksTheSector) {
  FaultInjector f({InWindow(LidarOcclusionParams{Eigen::Vector2d(0.0, 0.5)})}, 1, 1.0);
  const sim::LidarScan scan = Scan();
  f.BeginTick(0.1);
  ASSERT_TRUE(f.AltersScan());
  std::vector<double> ranges = scan.ranges;
  f.ApplyToScan(scan, ranges.data());
  int blanked = 0;
  for (int b = 0; b < scan.num_beams; ++b) {
    const double bearing = scan.angle_min + b * scan.angle_increment;
    const bool inside = bearing >= 0.0 && bearing <= 0.5;
    EXPECT_EQ(ranges[b], inside ? sim::kNoReturn : 5.0) << b;
    blanked += inside;
  }
  EXPECT_NEAR(blanked, 0.5 / scan.angle_increment, 1.5);
  f.BeginTick(0.2);
  EXPECT_FALSE(f.AltersScan());
}

TEST(FaultInjector, LidarGhostsInsideTheInfluenceBand) {
  FaultInjector f({InWindow(LidarGhostsParams{7})}, 3, 0.8);
  const sim::LidarScan scan = Scan();
  f.BeginTick(0.1);
  ASSERT_TRUE(f.AltersScan());
  for (int round = 0; round < 20; ++round) {
    std::vector<double> ranges = scan.ranges;
    f.ApplyToScan(scan, ranges.data());
    int changed = 0;
    for (double r : ranges) {
      if (r == 5.0) continue;
      ++changed;
      EXPECT_GE(r, scan.range_min);
      EXPECT_LE(r, scan.range_min + 0.8);
    }
    EXPECT_GE(changed, 1);  // two ghosts may fall on one beam
    EXPECT_LE(changed, 7);
  }
}

TEST(FaultInjector, CommandDropWithItsProbabilityOnlyInside) {
  const FaultSpec drop = MakeFault(CommandDropParams{0.3}, 1.0, 8.0);
  FaultInjector f({drop}, 5, 1.0);
  int dropped = 0, inside = 0;
  for (int k = 0; k < 1500; ++k) {
    f.BeginTick(k * kDt);
    const bool d = f.DropCommand();
    if (!drop.ActiveAt(k * kDt)) {
      EXPECT_FALSE(d) << k;
      continue;
    }
    ++inside;
    dropped += d;
  }
  EXPECT_EQ(inside, 1000);
  EXPECT_NEAR(dropped / 1000.0, 0.3, 0.05);
  FaultInjector never({MakeFault(CommandDropParams{0.0}, 1.0, 8.0)}, 5, 1.0);
  FaultInjector always({MakeFault(CommandDropParams{1.0}, 1.0, 8.0)}, 5, 1.0);
  never.BeginTick(2.0);
  always.BeginTick(2.0);
  EXPECT_FALSE(never.DropCommand());
  EXPECT_TRUE(always.DropCommand());
}

TEST(FaultInjector, LatencyJitterCoversOneToMaxTicks) {
  const FaultSpec jitter = MakeFault(LatencyJitterParams{5}, 1.0, 8.0);
  FaultInjector f({jitter}, 5, 1.0);
  std::vector<int> hits(6, 0);
  for (int k = 0; k < 1500; ++k) {
    f.BeginTick(k * kDt);
    const int latency = f.LatencyTicks(2);
    if (!jitter.ActiveAt(k * kDt)) {
      EXPECT_EQ(latency, 2) << k;
      continue;
    }
    ASSERT_GE(latency, 1);
    ASSERT_LE(latency, 5);
    ++hits[latency];
  }
  for (int l = 1; l <= 5; ++l) EXPECT_GT(hits[l], 150) << l;
}

// The draws of a seed repeat; another seed gives others; a fault's stream does not depend on
// what another fault draws.
TEST(FaultInjector, SameSeedSameDraws) {
  FaultSpec drop = Fault(FaultType::kCommandDrop, 0.0, 100.0);
  FaultSpec ghosts = Fault(FaultType::kLidarGhosts, 0.0, 100.0);
  auto draws = [&](std::uint64_t seed, bool scan) {
    FaultInjector f({ghosts, drop}, seed, 1.0);
    const sim::LidarScan s = Scan();
    std::vector<double> ranges = s.ranges;
    std::vector<bool> out;
    for (int k = 0; k < 200; ++k) {
      f.BeginTick(k * kDt);
      if (scan) f.ApplyToScan(s, ranges.data());
      out.push_back(f.DropCommand());
    }
    return out;
  };
  EXPECT_EQ(draws(7, false), draws(7, false));
  EXPECT_EQ(draws(7, false), draws(7, true));
  EXPECT_NE(draws(7, false), draws(8, false));
}

TEST(FaultInjector, RefusesMoreThan32Faults) {
  EXPECT_THROW(FaultInjector(std::vector<FaultSpec>(33, kWindow), 1, 1.0), std::invalid_argument);
  EXPECT_NO_THROW(FaultInjector(std::vector<FaultSpec>(32, kWindow), 1, 1.0));
}

TEST(FaultInjector, RefusesAFaultWithNoType) {
  EXPECT_THAT(::mm::test::ThrownMessage([] {
                FaultInjector f({kWindow, FaultSpec{}}, 1, 1.0);
              }),
              ::testing::HasSubstr("fault 1 has no type"));
}

// Each type's parameters are its own struct: the variant's alternative 1 + FaultType.
TEST(FaultSpec, ItsTypeIsTheAlternativeItHolds) {
  EXPECT_FALSE(FaultSpec{}.has_type());
  for (int i = 0; i < kNumFaultTypes; ++i) {
    const FaultSpec f = Fault(static_cast<FaultType>(i), 0.0, 1.0);
    ASSERT_TRUE(f.has_type());
    EXPECT_EQ(f.type(), static_cast<FaultType>(i));
  }
  const FaultSpec ghosts = MakeFault(LidarGhostsParams{9}, 0.0, 1.0);
  ASSERT_NE(ghosts.If<LidarGhostsParams>(), nullptr);
  EXPECT_EQ(ghosts.If<LidarGhostsParams>()->count, 9);
  EXPECT_EQ(ghosts.If<CommandDropParams>(), nullptr);
}

}  // namespace
}  // namespace mm::scenario
