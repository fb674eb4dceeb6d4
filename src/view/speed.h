// The viewer's speed: a ladder from x1/8 to x8 of real time, and "max" (as fast as the
// simulation goes, rendering at the display rate between batches of ticks).
#pragma once

#include <string>

namespace mm::view {

class Speed {
 public:
  /// "1/8", "1/4", "1/2", "1", "2", "4", "8" or "max"; throws std::invalid_argument naming them.
  static Speed Parse(const std::string& text);

  void Faster();  ///< one rung up (max stays max)
  void Slower();  ///< one rung down (x1/8 stays x1/8)
  bool max() const;
  double factor() const;      ///< simulated seconds per wall second; +inf for max
  std::string label() const;  ///< "x1/8" .. "x8", "max"

 private:
  int rung_ = 3;  // index into the ladder; 3 is real time
};

/// How many control ticks to take now so that simulated time keeps up with `speed` times the
/// wall clock. Credit carries the wall time owed between frames; it is capped so that a slow
/// frame (or a pause) does not make the simulation race to catch up afterwards.
class TickPacer {
 public:
  explicit TickPacer(double dt_s) : dt_(dt_s) {}
  /// `wall_s`: wall time since the last call. Returns the ticks due (0 or more); for max speed
  /// the caller runs ticks until its frame budget is spent instead.
  long Due(double wall_s, const Speed& speed);
  void Reset() { credit_s_ = 0.0; }

 private:
  double dt_;
  double credit_s_ = 0.0;  // simulated seconds owed
};

}  // namespace mm::view
