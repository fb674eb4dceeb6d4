// The statistics of a study's summary: success rates with Wilson score intervals, and
// quantiles of a metric over the trials.
#pragma once

#include <vector>

namespace mm::scenario {

struct RateInterval {
  double rate = 0.0;  ///< passed / n (0 for n = 0)
  double lo = 0.0, hi = 1.0;
};

/// The Wilson score 95 % interval (z = 1.959964) of `passed` successes in `n` trials: unlike
/// the normal approximation it stays inside [0, 1] and is not empty at 0 or n passes, where
/// a robustness study's rates usually are. n = 0 gives [0, 1].
RateInterval Wilson95(long passed, long n);

/// The q-quantile (0 <= q <= 1) of `sorted` (ascending, finite), by linear interpolation
/// between order statistics (Hyndman and Fan's type 7, R's and numpy's default). NaN if empty.
double Quantile(const std::vector<double>& sorted, double q);

}  // namespace mm::scenario
