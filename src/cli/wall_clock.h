// Wall-clock time of runs and batches, and how it compares with the simulated time.
#pragma once

#include <chrono>
#include <string>

namespace mm::cli {

using Clock = std::chrono::steady_clock;

/// Seconds of wall time since `start`.
double SecondsSince(Clock::time_point start);

/// "412x" (sim time over wall time), or "-" when either is zero.
std::string RealTimeFactor(double sim_s, double wall_s);

}  // namespace mm::cli
