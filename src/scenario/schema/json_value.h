// A small JSON value (internal to mm::scenario) for the scenario's JSON Schema: objects keep
// their members in insertion order, so the schema reads in the order of the declaration.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mm::scenario::detail {

class Json {
 public:
  static Json Object();
  static Json Array();
  static Json String(const std::string& s);
  static Json Number(double v);  // finite values only (JSON has no inf or NaN)
  static Json Integer(long long v);
  static Json Unsigned(unsigned long long v);
  static Json Bool(bool v);

  // Object member (replaces a member of the same key) and array item.
  Json& Set(const std::string& key, Json value);
  Json& Push(Json value);
  bool Has(const std::string& key) const;

  // Two-space indented text; arrays of scalars on one line.
  std::string Dump(int indent = 0) const;

 private:
  enum class Kind { kObject, kArray, kScalar };
  Kind kind_ = Kind::kScalar;
  std::string scalar_;                                 // the scalar's JSON text
  std::vector<std::pair<std::string, Json>> members_;  // objects: key, value; arrays: "", value
};

}  // namespace mm::scenario::detail
