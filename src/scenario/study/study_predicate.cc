#include <cmath>
#include <sstream>

#include "mm/scenario/study/study.h"
#include "scenario/schema/yaml_text.h"


namespace mm::scenario {

bool StudyPredicate::Holds(const Metrics& metrics) const {
  for (const auto& [key, v] : metrics) {
    if (key != metric) continue;
    if (std::isnan(v)) return false;
    switch (op) {
      case Op::kLess: return v < value;
      case Op::kLessEqual: return v <= value;
      case Op::kGreater: return v > value;
      case Op::kGreaterEqual: return v >= value;
      case Op::kEqual: return v == value;
      case Op::kNotEqual: return v != value;
    }
  }
  return false;  // a trial without the metric does not pass
}

bool ParseStudyPredicate(const std::string& name, const std::string& text, StudyPredicate* out,
                    std::string* error) {
  static const std::pair<const char*, StudyPredicate::Op> kOps[] = {
      {"<=", StudyPredicate::Op::kLessEqual}, {">=", StudyPredicate::Op::kGreaterEqual},
      {"==", StudyPredicate::Op::kEqual},     {"!=", StudyPredicate::Op::kNotEqual},
      {"<", StudyPredicate::Op::kLess},       {">", StudyPredicate::Op::kGreater}};
  std::istringstream in(text);
  std::string metric, op, number, rest;
  in >> metric >> op >> number >> rest;
  *error = "expected 'metric OP number' with OP one of < <= > >= == !=, found '" + text + "'";
  if (metric.empty() || number.empty() || !rest.empty()) return false;
  if (metric.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
      std::string::npos) {
    *error = "expected a metric name (letters, digits, '_'), found '" + metric + "'";
    return false;
  }
  bool op_ok = false;
  for (const auto& [spelling, kind] : kOps) {
    if (op == spelling) {
      out->op = kind;
      op_ok = true;
    }
  }
  double v = 0;
  if (!op_ok || !detail::ParseDouble(number, &v) || !std::isfinite(v)) return false;
  out->name = name;
  out->text = text;
  out->metric = metric;
  out->value = v;
  return true;
}

}  // namespace mm::scenario
