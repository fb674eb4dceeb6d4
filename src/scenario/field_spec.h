// What the one declaration of a scenario key says besides its name and C++ member (internal to
// mm::scenario): the value range, the scenario limit, the unit and the doc string. The field
// declarations (scenario_fields.h) build these; the reader checks them, the writer ignores
// them, the JSON Schema and the reference doc print them.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace mm::scenario::detail {

// ---- Value ranges -------------------------------------------------------------------------------

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool allow_inf = false;  // +inf allowed (e.g. "no saturation")

  bool Contains(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return allow_inf && v > 0 && hi == std::numeric_limits<double>::infinity();
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  // "a finite number >= 0", "a number > 0 or .inf", ...: the "expected" half of a message.
  std::string Describe() const;
};

inline constexpr Range kAny{};
inline constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, false, false};
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false,
                                    false};
inline constexpr Range kPositiveOrInf{0.0, std::numeric_limits<double>::infinity(), true, false,
                                      true};
constexpr Range Between(double lo, double hi) { return Range{lo, hi, false, false, false}; }

// A scenario limit inside a key's Range: values no experiment needs, refused because a count or
// a period derived from them (ticks, substeps, sample indices) would leave its type or make no
// sense. Checked after the Range, so a wrong sign still reads "expected a finite number > 0";
// the message names the limit and why: "expected a value in [0.008, 1e+06] s (...), found 1e300".
struct Limit {
  double lo = -std::numeric_limits<double>::infinity();  // inclusive
  double hi = std::numeric_limits<double>::infinity();   // inclusive
  const char* unit = "";                                 // "s", "Hz", ...
  const char* why = "";                                  // a few words for the message
  bool IsSet() const { return std::isfinite(lo) || std::isfinite(hi); }
  // "at least 1e-05 s", "at most 1e+06 s", "a value in [0.1, 10000] Hz".
  std::string Describe() const;
};

// ---- Field specs --------------------------------------------------------------------------------

// A check of one value beyond its range (the timestep divides the control period, a non-zero
// axis): "" when the value is fine, else the "expected" half of the message.
template <typename T>
using ValueCheck = std::function<std::string(const T&)>;

struct NumberSpec {
  Range range = kAny;
  const char* unit = "";
  const char* doc = "";
  Limit limit = {};
  ValueCheck<double> check = nullptr;
  double* mirror = nullptr;  // a second member that holds the same value (written on read)
};

struct IntSpec {
  long long lo = 0;
  long long hi = std::numeric_limits<long long>::max();
  const char* doc = "";
  // Non-empty: only these values within [lo, hi] (the JSON Schema's enum); `only_expected` is
  // the "expected" half of the message for another value: "1 or 3 (...)".
  std::vector<long long> only = {};
  const char* only_expected = "";
};

struct VectorSpec {
  Range range = kAny;
  const char* unit = "";
  const char* doc = "";
  bool scalar_ok = false;  // one number stands for all
  bool nonzero = false;    // an axis: the zero vector is refused
};

// Lists of maps (the schedule's steps, the posts) and of vectors (the human's path).
struct ListSpec {
  const char* item_what = "";  // "steps": the plural in "at most 1000 steps"
  const char* expected = "";   // "a list of steps {t_s: ..., wrench: [...]}"
  const char* doc = "";
  std::size_t max_items = 0;
  bool all_keys_required = false;      // each item must give every key (no defaults)
  const char* required_key = nullptr;  // each item must give this key (the others default)
};

// A rule across fields, checked after its section was read: an empty path when it holds, else
// the key (relative to the section) to report at and the message.
struct RuleError {
  std::string path;
  std::string message;
};

}  // namespace mm::scenario::detail
