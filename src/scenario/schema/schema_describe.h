// The words and bounds that the JSON Schema and the reference doc share (internal to
// mm::scenario): a field's effective bounds (its Range within its scenario Limit) and its
// description with the unit.
#pragma once

#include <string>

#include "scenario/schema/field_spec.h"

namespace mm::scenario::detail {

// The tighter of a Range and a Limit on each side; a limit bound is inclusive.
struct Bounds {
  double lo, hi;
  bool lo_open, hi_open;
  bool allow_inf;
};
Bounds Effective(const Range& range, const Limit& limit);

// "doc (unit)", or the doc alone without a unit.
std::string WithUnit(const char* doc, const char* unit);

// The allowed values of a number in words: "a finite number > 0; scenario limit: ...".
std::string Allowed(const Range& range, const Limit& limit);

}  // namespace mm::scenario::detail
