#include "wall_clock.h"

#include "progress.h"

namespace mm::cli {

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string RealTimeFactor(double sim_s, double wall_s) {
  return wall_s > 0.0 && sim_s > 0.0 ? Format("%.0fx", sim_s / wall_s) : "-";
}

}  // namespace mm::cli
