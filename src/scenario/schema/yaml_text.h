// Text helpers shared by the scenario reader and writer (internal to mm::scenario): lists and
// numbers in YAML spelling, quoting, key paths, near-miss suggestions for a mistyped name, and
// the "found ..." half of an error message.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace mm::scenario::detail {

using Keys = std::vector<std::string_view>;

// The YAML text parsed; a syntax error is a ScenarioError at SOURCE:line:column.
YAML::Node ParseYamlText(const std::string& yaml, const std::string& source);

std::string Join(const std::vector<std::string>& items, const char* sep = ", ");
std::string Join(const Keys& items);

// Shortest text that parses back to the same double (std::to_chars), in YAML's spelling for
// the non-finite values.
std::string FormatNumber(double v);

template <int N>
std::string FormatList(const Eigen::Matrix<double, N, 1>& v) {
  std::string out = "[";
  for (int i = 0; i < N; ++i) {
    if (i) out += ", ";
    out += FormatNumber(v[i]);
  }
  return out + "]";
}

// A list of any length (a robot's arm joints).
template <class V>
std::string FormatDynamicList(const V& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    out += FormatNumber(v[i]);
  }
  return out + "]";
}

// `s` as a double-quoted YAML string.
std::string Quote(const std::string& s);

// Levenshtein distance in half edits: a case difference costs 1, any other edit 2.
int EditDistance(std::string_view a, std::string_view b);

// The closest valid name, if it is close enough to be a plausible typo: at most two edits
// (case changes count half) and fewer edits than the word has letters.
std::string Suggest(std::string_view word, const Keys& valid);

// Key paths as messages spell them: "controller.Q", "controller.Q[2]".
std::string ChildPath(const std::string& parent, std::string_view key);
std::string IndexPath(const std::string& parent, int i);

// A scalar written in quotes in the file (a string, never a number or a bool).
bool IsQuoted(const YAML::Node& n);

// YAML 1.2 core-schema floats: decimal or exponent notation, and .inf / .nan spellings.
bool ParseDouble(const std::string& s, double* out);

// `s` itself, or its first 60 characters and "... (N characters)" when it is longer than 80:
// a message about a multi-kB value should still be one readable line.
std::string Abbreviate(const std::string& s);

// "found ..." text for a node of the wrong kind or value.
std::string Describe(const YAML::Node& n);

}  // namespace mm::scenario::detail
