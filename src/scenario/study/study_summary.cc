#include "mm/scenario/study/study_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mm::scenario {

RateInterval Wilson95(long passed, long n) {
  RateInterval out;
  if (n <= 0) return out;
  constexpr double z = 1.959963984540054;  // the normal's 97.5 % point
  const double nd = static_cast<double>(n), p = static_cast<double>(passed) / nd;
  const double z2n = z * z / nd;
  const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / nd + 0.25 * z2n / nd);
  out.rate = p;
  out.lo = std::max(0.0, centre - half);
  out.hi = std::min(1.0, centre + half);
  return out;
}

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace mm::scenario
