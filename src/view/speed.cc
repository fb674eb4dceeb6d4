#include "view/speed.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mm::view {
namespace {

constexpr int kRungs = 8;
const char* const kNames[kRungs] = {"1/8", "1/4", "1/2", "1", "2", "4", "8", "max"};
// A frame may owe at most this much wall time: slow frames (software GL, high quality) still
// keep real time, and the catch-up after a stall stays short.
constexpr double kMaxCreditWallS = 0.25;

}  // namespace

Speed Speed::Parse(const std::string& text) {
  for (int i = 0; i < kRungs; ++i) {
    if (text == kNames[i]) {
      Speed s;
      s.rung_ = i;
      return s;
    }
  }
  std::string choices;
  for (const char* n : kNames) choices += (choices.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("speed '" + text + "' not known; available: [" + choices + "]");
}

void Speed::Faster() { rung_ = std::min(rung_ + 1, kRungs - 1); }
void Speed::Slower() { rung_ = std::max(rung_ - 1, 0); }
bool Speed::max() const { return rung_ == kRungs - 1; }

double Speed::factor() const {
  if (max()) return std::numeric_limits<double>::infinity();
  return std::ldexp(1.0, rung_ - 3);  // 2^(rung - 3): 1/8 .. 8
}

std::string Speed::label() const { return max() ? "max" : std::string("x") + kNames[rung_]; }

long TickPacer::Due(double wall_s, const Speed& speed) {
  if (speed.max()) return 0;
  const double f = speed.factor();
  credit_s_ = std::min(credit_s_ + std::max(0.0, wall_s) * f, kMaxCreditWallS * f + dt_);
  const long ticks = static_cast<long>(std::floor(credit_s_ / dt_ + 1e-9));
  credit_s_ -= ticks * dt_;
  return ticks;
}

}  // namespace mm::view
