#include "scenario/schema/yaml_text.h"

#include "mm/control/fields.h"
#include "mm/scenario/scenario.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

namespace mm::scenario::detail {

YAML::Node ParseYamlText(const std::string& yaml, const std::string& source) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 0 : e.mark.column + 1;
    std::string where = source;
    if (line > 0) where += ":" + std::to_string(line) + ":" + std::to_string(column);
    throw ScenarioError(where + ": YAML syntax error: " + e.msg, source, line, column, "");
  }
}

std::string Join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += sep;
    out += items[i];
  }
  return out;
}

std::string Join(const Keys& items) {
  std::vector<std::string> s(items.begin(), items.end());
  return Join(s);
}

std::string FormatNumber(double v) { return control::FormatNumber(v); }

std::string Quote(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  // In half edits: an insertion or deletion costs 2, at the ends as anywhere.
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = 2 * static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = 2 * static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      // Case differences count half as much as other edits ("kp" for "Kp" is the likeliest).
      const bool same = a[i - 1] == b[j - 1];
      const bool same_ci = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                           std::tolower(static_cast<unsigned char>(b[j - 1]));
      const int sub = same ? 0 : (same_ci ? 1 : 2);
      cur[j] = std::min({prev[j] + 2, cur[j - 1] + 2, prev[j - 1] + sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string Suggest(std::string_view word, const Keys& valid) {
  std::string best;
  int best_d = 1 << 30;
  for (std::string_view v : valid) {
    const int d = EditDistance(word, v);
    if (d < best_d) {
      best_d = d;
      best = std::string(v);
    }
  }
  const int limit = std::min(4, static_cast<int>(std::max(word.size(), best.size())) * 2 - 1);
  return best_d <= limit ? best : std::string();
}

std::string ChildPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string IndexPath(const std::string& parent, int i) {
  return parent + "[" + std::to_string(i) + "]";
}

bool IsQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

bool ParseDouble(const std::string& s, double* out) {
  static const char* const kPosInf[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"};
  static const char* const kNegInf[] = {"-.inf", "-.Inf", "-.INF"};
  static const char* const kNan[] = {".nan", ".NaN", ".NAN"};
  for (const char* w : kPosInf) {
    if (s == w) return *out = std::numeric_limits<double>::infinity(), true;
  }
  for (const char* w : kNegInf) {
    if (s == w) return *out = -std::numeric_limits<double>::infinity(), true;
  }
  for (const char* w : kNan) {
    if (s == w) return *out = std::numeric_limits<double>::quiet_NaN(), true;
  }
  // strtod alone would also take "inf", "nan" and hex floats; YAML calls those strings.
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  if (s.find_first_of("0123456789") == std::string::npos) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

std::string Abbreviate(const std::string& s) {
  if (s.size() <= 80) return s;
  return s.substr(0, 60) + "... (" + std::to_string(s.size()) + " characters)";
}

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing (null)";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  if (IsQuoted(n)) return "the string " + Abbreviate(Quote(n.Scalar()));
  double number = 0.0;
  if (ParseDouble(n.Scalar(), &number)) return Abbreviate(n.Scalar());
  return "'" + Abbreviate(n.Scalar()) + "'";
}

}  // namespace mm::scenario::detail
