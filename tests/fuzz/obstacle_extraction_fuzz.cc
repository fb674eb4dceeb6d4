// Fuzzes ObstacleExtractor::Extract on arbitrary scans: ranges with NaN, +-inf, negatives,
// zeros and far returns; any configuration that Validate accepts; any sensor pose and output
// capacity. Extract promises never to throw or allocate and to keep at most `capacity`
// circles, the nearest ones; this target checks those promises and that every circle is a
// finite, non-negative circle within the configured distance.
//
// Input layout (tests/fuzz/fuzz_input.h encodings; tests/fuzz/make_scan_seeds.py writes it):
// method byte, the config fields, the scan's angles and range limits, the sensor pose, the
// capacity byte, then one Range() per beam until the input ends.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "fuzz_check.h"
#include "fuzz_input.h"
#include "mm/control/obstacle_extraction.h"

namespace {

using mm::control::CircleObstacle;
using mm::control::ExtractionInfo;
using mm::control::ExtractionMethod;
using mm::control::ObstacleExtractionConfig;
using mm::control::ObstacleExtractor;
using mm::control::ScanView;
using mm::control::Vector2d;

constexpr double kPi = 3.14159265358979323846;
// Beyond a few scans' worth the target only gets slower, not more interesting.
constexpr std::size_t kMaxBeams = 4096;

ObstacleExtractionConfig ReadConfig(mm::fuzz::FuzzInput& in) {
  ObstacleExtractionConfig c;
  c.method = (in.Byte() & 1) ? ExtractionMethod::kBuckets : ExtractionMethod::kClusters;
  c.reference_S.x() = in.Param(c.reference_S.x(), -5.0, 5.0);
  c.reference_S.y() = in.Param(c.reference_S.y(), -5.0, 5.0);
  auto& b = c.buckets;
  b.angle_min_rad = in.Param(b.angle_min_rad, -2 * kPi, 2 * kPi);
  b.angle_max_rad = in.Param(b.angle_max_rad, -2 * kPi, 2 * kPi);
  b.num_buckets = in.IntParam(b.num_buckets);
  b.max_distance_m = in.Param(b.max_distance_m, 0.0, 50.0);
  b.obstacle_radius_m = in.Param(b.obstacle_radius_m, 0.0, 2.0);
  auto& k = c.clusters;
  k.angle_min_rad = in.Param(k.angle_min_rad, -2 * kPi, 2 * kPi);
  k.angle_max_rad = in.Param(k.angle_max_rad, -2 * kPi, 2 * kPi);
  k.max_distance_m = in.Param(k.max_distance_m, 0.0, 50.0);
  k.gap_m = in.Param(k.gap_m, 0.0, 2.0);
  k.gap_incidence_rad = in.Param(k.gap_incidence_rad, 0.0, kPi / 2);
  k.max_object_size_m = in.Param(k.max_object_size_m, 0.0, 5.0);
  k.chunk_length_m = in.Param(k.chunk_length_m, 0.0, 2.0);
  k.radius_min_m = in.Param(k.radius_min_m, 0.0, 1.0);
  return c;
}

bool SameOutput(const std::vector<CircleObstacle>& a, const std::vector<CircleObstacle>& b, int n) {
  for (int k = 0; k < n; ++k) {
    if (!(a[k].p_W == b[k].p_W) || a[k].r != b[k].r) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mm::fuzz::FuzzInput in(data, size);
  const ObstacleExtractionConfig config = ReadConfig(in);
  try {
    mm::control::Validate(config);
  } catch (const std::invalid_argument&) {
    return 0;  // outside the validated bounds: the constructor would refuse it
  }
  const ObstacleExtractor extractor(config);

  ScanView scan;
  // Defaults: the UST-10LX, 270 deg in 0.25 deg steps.
  scan.angle_min = in.Param(-0.75 * kPi, -4 * kPi, 4 * kPi);
  scan.angle_increment = in.Param(0.25 * kPi / 180, -0.5, 0.5);
  scan.range_min = in.Param(0.02, 0.0, 5.0);
  scan.range_max = in.Param(30.0, 0.0, 60.0);
  scan.sensor_pose_W.x() = in.Param(0.0, -1e4, 1e4);
  scan.sensor_pose_W.y() = in.Param(0.0, -1e4, 1e4);
  scan.sensor_pose_W.z() = in.Param(0.0, -10 * kPi, 10 * kPi);
  const int capacity = static_cast<int>(in.Byte()) - 1;  // -1 .. 254

  // Exactly sized buffers, so that ASan sees any read or write past their ends.
  std::vector<double> ranges;
  while (in.remaining() > 0 && ranges.size() < kMaxBeams) ranges.push_back(in.Range());
  scan.ranges = ranges.empty() ? nullptr : ranges.data();
  scan.num_beams = static_cast<int>(ranges.size());
  std::vector<CircleObstacle> out(static_cast<std::size_t>(std::max(capacity, 0)));

  ExtractionInfo info;
  const int n = extractor.Extract(scan, out.empty() ? nullptr : out.data(), capacity, &info);

  MM_FUZZ_CHECK(n >= 0 && n <= std::max(capacity, 0));
  MM_FUZZ_CHECK(info.num_candidates == n + info.num_dropped);
  MM_FUZZ_CHECK(n == std::min(info.num_candidates, std::max(capacity, 0)));
  MM_FUZZ_CHECK(info.num_returns >= 0 && info.num_returns <= scan.num_beams);
  MM_FUZZ_CHECK(info.num_groups >= 0 && info.num_groups <= info.num_returns);
  if (!info.scan_ok) MM_FUZZ_CHECK(n == 0 && info.num_returns == 0);

  const bool buckets = config.method == ExtractionMethod::kBuckets;
  const double max_distance =
      buckets ? config.buckets.max_distance_m : config.clusters.max_distance_m;
  const double c = std::cos(scan.sensor_pose_W.z()), s = std::sin(scan.sensor_pose_W.z());
  const Vector2d ref_W = scan.sensor_pose_W.head<2>() +
                         Vector2d(c * config.reference_S.x() - s * config.reference_S.y(),
                                  s * config.reference_S.x() + c * config.reference_S.y());
  for (int k = 0; k < n; ++k) {
    const CircleObstacle& o = out[k];
    MM_FUZZ_CHECK(o.p_W.allFinite() && std::isfinite(o.r) && o.r >= 0.0);
    if (buckets) {
      MM_FUZZ_CHECK(o.r == config.buckets.obstacle_radius_m);
    } else {
      MM_FUZZ_CHECK(o.r >= config.clusters.radius_min_m);
    }
    // Within max_distance of the reference, up to the round-off of two frame changes.
    const double distance = (o.p_W - ref_W).norm() - o.r;
    const double tolerance = 1e-9 * (1.0 + o.p_W.norm() + ref_W.norm() + o.r);
    MM_FUZZ_CHECK(distance <= max_distance + tolerance);
  }

  // A pure function of its inputs.
  std::vector<CircleObstacle> again(out.size());
  ExtractionInfo info2;
  const int n2 = extractor.Extract(scan, again.empty() ? nullptr : again.data(), capacity, &info2);
  MM_FUZZ_CHECK(n2 == n && info2.num_candidates == info.num_candidates &&
                info2.num_returns == info.num_returns && SameOutput(out, again, n));
  return 0;
}
