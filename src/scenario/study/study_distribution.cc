#include "scenario/study/study_distribution.h"

#include <cmath>
#include <limits>
#include <vector>

#include "scenario/study/unit_uniform.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario::detail {
namespace {

enum class Kind { kLiteral, kUniform, kInteger, kNormal, kChoice };

// A distribution is a map of exactly one of these keys; any other map is a literal.
Kind KindOf(const YAML::Node& n) {
  if (!n.IsMap() || n.size() != 1) return Kind::kLiteral;
  const std::string key = n.begin()->first.Scalar();
  if (key == "uniform") return Kind::kUniform;
  if (key == "integer") return Kind::kInteger;
  if (key == "normal") return Kind::kNormal;
  if (key == "choice") return Kind::kChoice;
  return Kind::kLiteral;
}

const YAML::Node Arg(const YAML::Node& n) { return n.begin()->second; }

bool Number(const YAML::Node& n, double* out) {
  return n.IsScalar() && !IsQuoted(n) && ParseDouble(n.Scalar(), out) && std::isfinite(*out);
}

// [lo, hi] with lo <= hi, finite; integers if `integer`.
void CheckRange(const YAML::Node& range, const char* what, bool integer, const ValueError& fail) {
  double lo = 0, hi = 0;
  const bool ok = range.IsSequence() && range.size() == 2 && Number(range[0], &lo) &&
                  Number(range[1], &hi) && lo <= hi &&
                  (!integer || (lo == std::floor(lo) && hi == std::floor(hi) &&
                                std::abs(lo) < 1e15 && std::abs(hi) < 1e15));
  if (!ok) {
    fail(range, std::string("expected ") + what + ": [lo, hi], two finite numbers with lo <= hi" +
                    (integer ? ", both integers" : "") + ", found " + Describe(range));
  }
}

// {mean: m, sd: s > 0, min: a, max: b}: the bounds optional, a < b, and the mean's +-10 sd
// within them wide enough that rejection ends (at least 1e-6 of the mass inside).
void CheckNormal(const YAML::Node& spec, const ValueError& fail) {
  const std::string what = "normal: {mean: m, sd: s > 0, min: a, max: b} (min, max optional)";
  if (!spec.IsMap()) fail(spec, "expected " + what + ", found " + Describe(spec));
  double mean = 0, sd = 0, lo = -INFINITY, hi = INFINITY;
  for (const auto& kv : spec) {
    const std::string key = kv.first.Scalar();
    double* slot = key == "mean" ? &mean : key == "sd" ? &sd : key == "min" ? &lo
                                   : key == "max"                ? &hi
                                                                 : nullptr;
    if (slot == nullptr) fail(kv.first, "unknown key '" + key + "' in " + what);
    if (!Number(kv.second, slot)) fail(kv.second, "expected a finite number, found " +
                                                      Describe(kv.second));
  }
  if (!spec["mean"] || !spec["sd"]) fail(spec, "expected " + what + " with mean and sd");
  if (!(sd > 0)) fail(spec["sd"], "expected sd > 0");
  if (!(lo < hi)) fail(spec, "expected min < max");
  // Rejection needs the window to hold some mass: within 4.75 sd of the mean (P > 1e-6).
  if (hi < mean - 4.75 * sd || lo > mean + 4.75 * sd) {
    fail(spec, "the window [min, max] lies beyond 4.75 sd of the mean: almost no draw lands in it");
  }
}

// A standard normal draw (Box-Muller on the stream's own uniforms, so the same everywhere the
// standard library's log, sqrt and cos agree).
double StandardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - UnitUniform(rng);  // (0, 1]
  const double u2 = UnitUniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double Get(const YAML::Node& n, const char* key, double fallback) {
  double v = fallback;
  if (n[key]) ParseDouble(n[key].Scalar(), &v);
  return v;
}

std::string DrawNormal(const YAML::Node& spec, std::mt19937_64& rng) {
  const double mean = Get(spec, "mean", 0), sd = Get(spec, "sd", 1);
  const double lo = Get(spec, "min", -INFINITY), hi = Get(spec, "max", INFINITY);
  // At least 1e-6 of the mass is inside (CheckNormal): 1e8 tries fail with p < e^-100.
  for (long tries = 0; tries < 100000000; ++tries) {
    const double x = mean + sd * StandardNormal(rng);
    if (x >= lo && x <= hi) return FormatNumber(x);
  }
  return FormatNumber(std::clamp(mean, lo, hi));
}

// A scalar literal as flow YAML: as written, quoted again if it was quoted.
std::string LiteralScalar(const YAML::Node& n) {
  if (n.IsNull()) return "null";
  return IsQuoted(n) ? Quote(n.Scalar()) : n.Scalar();
}

}  // namespace

void CheckStudyValue(const YAML::Node& value, const ValueError& fail) {
  switch (KindOf(value)) {
    case Kind::kUniform:
      return CheckRange(Arg(value), "uniform", false, fail);
    case Kind::kInteger:
      return CheckRange(Arg(value), "integer", true, fail);
    case Kind::kNormal:
      return CheckNormal(Arg(value), fail);
    case Kind::kChoice: {
      const YAML::Node options = Arg(value);
      if (!options.IsSequence() || options.size() == 0) {
        fail(options, "expected choice: a non-empty list of values, found " + Describe(options));
      }
      for (const YAML::Node& option : options) CheckStudyValue(option, fail);
      return;
    }
    case Kind::kLiteral:
      if (value.IsSequence()) {
        for (const YAML::Node& item : value) CheckStudyValue(item, fail);
      } else if (value.IsMap()) {
        for (const auto& kv : value) CheckStudyValue(kv.second, fail);
      }
      return;
  }
}

std::string DrawStudyValue(const YAML::Node& value, std::mt19937_64& rng) {
  switch (KindOf(value)) {
    case Kind::kUniform: {
      double lo = 0, hi = 0;
      ParseDouble(Arg(value)[0].Scalar(), &lo);
      ParseDouble(Arg(value)[1].Scalar(), &hi);
      return FormatNumber(lo + (hi - lo) * UnitUniform(rng));
    }
    case Kind::kInteger: {
      double lo = 0, hi = 0;
      ParseDouble(Arg(value)[0].Scalar(), &lo);
      ParseDouble(Arg(value)[1].Scalar(), &hi);
      // Exact: the width is below 2^51, and the top 53 bits are uniform.
      const double width = hi - lo + 1;
      const double k = std::min(std::floor(UnitUniform(rng) * width), width - 1);
      return FormatNumber(lo + k);
    }
    case Kind::kNormal:
      return DrawNormal(Arg(value), rng);
    case Kind::kChoice: {
      const YAML::Node options = Arg(value);
      const std::size_t k =
          std::min(options.size() - 1, static_cast<std::size_t>(UnitUniform(rng) *
                                                                 static_cast<double>(options.size())));
      return DrawStudyValue(options[k], rng);
    }
    case Kind::kLiteral:
      break;
  }
  if (value.IsSequence()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      out += (i ? ", " : "") + DrawStudyValue(value[i], rng);
    }
    return out + "]";
  }
  if (value.IsMap()) {
    std::string out = "{";
    bool first = true;
    for (const auto& kv : value) {
      out += (first ? "" : ", ") + kv.first.Scalar() + ": " + DrawStudyValue(kv.second, rng);
      first = false;
    }
    return out + "}";
  }
  return LiteralScalar(value);
}

}  // namespace mm::scenario::detail
