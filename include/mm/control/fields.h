// The vocabulary of a config's one declaration of its fields, in the style of Drake's
// Serialize(Archive*): next to each config struct, `template <class A> void Fields(A& a,
// Config& c)` makes one call per field with its key, its member, its range, unit and doc
// string, and one a.Rule call per rule across fields. Archives walk that declaration: the
// library's ValidatingArchive (validating_archive.h) checks a config at construction; the
// scenario layer's reader, writer, JSON Schema and reference doc read and print it. So a range
// is written once, here, and mm::control needs neither yaml-cpp nor MuJoCo to use it.
//
// The archive concept (what Fields may call; every archive implements each):
//   a.Number(key, double*, NumberSpec)          a.Integer(key, int*, IntSpec)
//   a.Bool(key, bool*, doc)                      a.Enum(key, E*, what, choices, doc)
//   a.template Vector<N>(key, Matrix<N,1>*, VectorSpec)
//   a.Vector(key, VectorNd*, VectorSpec)         (robot-sized, dims.h: library configs only;
//                                                 ValidatingArchive implements it)
//   a.List(key, std::vector<T>*, ListSpec, item_fields(archive, T&))
//   a.template VectorList<N>(key, std::vector<Matrix<N,1>>*, ListSpec, VectorSpec)
//   a.Section(key, doc, fields(archive))         a.Rule(text, () -> RuleError)
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mm::control {

/// The shortest text that reads back as `v`; ".inf", "-.inf", ".nan" as YAML spells them.
inline std::string FormatNumber(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

// ---- Value ranges -------------------------------------------------------------------------------

/// The values a number may take; NaN never, +inf only with allow_inf.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool allow_inf = false;  ///< +inf allowed (e.g. "no saturation")

  bool Contains(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return allow_inf && v > 0 && hi == std::numeric_limits<double>::infinity();
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  /// "a finite number >= 0", "a number > 0 or .inf", ...: the "expected" half of a message.
  std::string Describe() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    std::string s = allow_inf ? "a number" : "a finite number";
    if (has_lo && has_hi) {
      s += std::string(" in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " +
           FormatNumber(hi) + (hi_open ? ")" : "]");
    } else if (has_lo) {
      s += std::string(lo_open ? " > " : " >= ") + FormatNumber(lo);
    } else if (has_hi) {
      s += std::string(hi_open ? " < " : " <= ") + FormatNumber(hi);
    }
    if (allow_inf) s += " or .inf";
    return s;
  }
};

inline constexpr Range kAny{};
inline constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, false, false};
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false,
                                    false};
inline constexpr Range kPositiveOrInf{0.0, std::numeric_limits<double>::infinity(), true, false,
                                      true};
constexpr Range Between(double lo, double hi) { return Range{lo, hi, false, false, false}; }

/// A bound inside a key's Range on values no use needs, refused because a count or a period
/// derived from them (ticks, substeps, sample indices) would leave its type or make no sense.
/// Checked after the Range, so a wrong sign still reads "expected a finite number > 0"; the
/// message names the limit and why: "expected a value in [0.008, 1e+06] s (...), found 1e300".
struct Limit {
  double lo = -std::numeric_limits<double>::infinity();  ///< inclusive
  double hi = std::numeric_limits<double>::infinity();   ///< inclusive
  const char* unit = "";                                 ///< "s", "Hz", ...
  const char* why = "";                                  ///< a few words for the message
  bool IsSet() const { return std::isfinite(lo) || std::isfinite(hi); }
  bool Contains(double v) const { return v >= lo && v <= hi; }
  /// "at least 1e-05 s", "at most 1e+06 s", "a value in [0.1, 10000] Hz".
  std::string Describe() const {
    const std::string u = *unit ? std::string(" ") + unit : "";
    if (std::isfinite(lo) && std::isfinite(hi)) {
      return "a value in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]" + u;
    }
    if (std::isfinite(lo)) return "at least " + FormatNumber(lo) + u;
    return "at most " + FormatNumber(hi) + u;
  }
};

// ---- Field specs --------------------------------------------------------------------------------

/// A check of one value beyond its range (the timestep divides the control period): "" when
/// the value is fine, else the "expected" half of the message.
template <typename T>
using ValueCheck = std::function<std::string(const T&)>;

struct NumberSpec {
  Range range = kAny;
  const char* unit = "";
  const char* doc = "";
  Limit limit = {};
  ValueCheck<double> check = nullptr;
  double* mirror = nullptr;  ///< a second member that holds the same value (written on read)
};

struct IntSpec {
  long long lo = 0;
  long long hi = std::numeric_limits<long long>::max();
  const char* doc = "";
  /// Non-empty: only these values within [lo, hi] (the JSON Schema's enum); `only_expected` is
  /// the "expected" half of the message for another value: "1 or 3 (...)".
  std::vector<long long> only = {};
  const char* only_expected = "";

  bool Contains(long long v) const {
    if (v < lo || v > hi) return false;
    if (only.empty()) return true;
    for (long long o : only) {
      if (o == v) return true;
    }
    return false;
  }
  /// "an integer in [0, 256]", "an integer >= 1".
  std::string Describe() const {
    if (!only.empty()) return only_expected;
    if (hi == std::numeric_limits<long long>::max()) return "an integer >= " + std::to_string(lo);
    return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
};

struct VectorSpec {
  Range range = kAny;
  const char* unit = "";
  const char* doc = "";
  bool scalar_ok = false;  ///< one number stands for all
  bool nonzero = false;    ///< an axis: the zero vector is refused
  /// Names entry i in the library's messages ("base wz"); null: the index alone.
  std::string_view (*entry_name)(int) = nullptr;
};

/// Lists of maps (the schedule's steps, the posts) and of vectors (the human's path).
struct ListSpec {
  const char* item_what = "";  ///< "steps": the plural in "at most 1000 steps"
  const char* expected = "";   ///< "a list of steps {t_s: ..., wrench: [...]}"
  const char* doc = "";
  std::size_t max_items = 0;
  bool all_keys_required = false;      ///< each item must give every key (no defaults)
  const char* required_key = nullptr;  ///< each item must give this key (the others default)
};

/// A rule across fields: an empty path when it holds, else the key (relative to the config or
/// section) to report at and the message ("expected safety_m < influence_m = 1, found 2").
struct RuleError {
  std::string path;
  std::string message;
};

/// (name, value) for each of the Count values of an enum, named by ToString(E) (found by ADL).
template <typename E, int Count>
const std::vector<std::pair<std::string, E>>& EnumChoices() {
  static const std::vector<std::pair<std::string, E>> choices = [] {
    std::vector<std::pair<std::string, E>> out;
    for (int i = 0; i < Count; ++i) {
      const E e = static_cast<E>(i);
      out.emplace_back(std::string(ToString(e)), e);
    }
    return out;
  }();
  return choices;
}

}  // namespace mm::control
