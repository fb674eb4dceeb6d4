#include "scenario/schema/schema_describe.h"

#include <cmath>

namespace mm::scenario::detail {

Bounds Effective(const Range& r, const Limit& l) {
  Bounds b{r.lo, r.hi, r.lo_open, r.hi_open, r.allow_inf};
  if (l.lo > b.lo || (l.lo == b.lo && !std::isinf(l.lo))) {
    b.lo_open = l.lo == b.lo && b.lo_open;
    b.lo = l.lo;
  }
  if (l.hi < b.hi) {
    b.hi = l.hi;
    b.hi_open = false;
    b.allow_inf = false;
  }
  return b;
}

std::string WithUnit(const char* doc, const char* unit) {
  return *unit ? std::string(doc) + " (" + unit + ")" : std::string(doc);
}

std::string Allowed(const Range& range, const Limit& limit) {
  std::string s = range.Describe();
  if (!limit.IsSet()) return s;
  // The reference doc is the users' table of the scenario limits: each says why it exists.
  std::string why = limit.why;
  const std::string prefix = "scenario limit: ";
  if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
  s += "; scenario limit: " + limit.Describe();
  if (!why.empty()) s += " (" + why + ")";
  return s;
}

}  // namespace mm::scenario::detail
