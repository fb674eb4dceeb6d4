#include "sweep_grid.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace mm::cli {

namespace {

// Splits "a,b,[1,2],c" at the commas outside brackets and braces.
std::vector<std::string> SplitValues(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// A run-name-safe form of a value: letters, digits, '.', '-' kept, the rest '_'.
std::string NamePart(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-';
    out += ok ? c : '_';
  }
  return out;
}

}  // namespace

std::vector<SweepPoint> SweepGrid(const std::vector<std::string>& params) {
  // The size first, before any point is built: a grid of 20 parameters of 10 values would
  // otherwise allocate 1e20 points.
  double points = 1.0;
  std::string sizes;
  for (const std::string& param : params) {
    const auto eq = param.find('=');
    const double n = eq == std::string::npos
                         ? 1.0
                         : static_cast<double>(SplitValues(param.substr(eq + 1)).size());
    points *= n;
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(static_cast<long>(n));
  }
  if (points > static_cast<double>(kMaxSweepPoints)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.4g", points);
    throw std::invalid_argument("--param: the grid has " + sizes + " = " + count +
                                " points; expected at most " + std::to_string(kMaxSweepPoints) +
                                " (one run each)");
  }
  std::vector<SweepPoint> grid(1);
  for (const std::string& param : params) {
    const auto eq = param.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--param " + param + ": expected KEY=v1,v2,...");
    }
    const std::string key = param.substr(0, eq);
    std::vector<std::string> values = SplitValues(param.substr(eq + 1));
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i].empty()) throw std::invalid_argument("--param " + param + ": empty value");
      if (std::find(values.begin(), values.begin() + i, values[i]) != values.begin() + i) {
        throw std::invalid_argument("--param " + param + ": the value '" + values[i] +
                                    "' is given twice");
      }
    }
    const auto dot = key.rfind('.');
    const std::string short_key = dot == std::string::npos ? key : key.substr(dot + 1);
    std::vector<SweepPoint> next;
    for (const SweepPoint& point : grid) {
      for (const std::string& v : values) {
        SweepPoint p = point;
        p.keys.push_back(key);
        p.values.push_back(v);
        p.suffix += "_" + NamePart(short_key) + "-" + NamePart(v);
        next.push_back(std::move(p));
      }
    }
    grid = std::move(next);
  }
  return grid;
}

std::vector<std::string> SweepPoint::Overrides(std::vector<std::string> base) const {
  for (std::size_t i = 0; i < keys.size(); ++i) base.push_back(keys[i] + "=" + values[i]);
  return base;
}

}  // namespace mm::cli
