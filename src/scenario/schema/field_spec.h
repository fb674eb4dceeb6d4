// What the one declaration of a scenario key says besides its name and C++ member (internal to
// mm::scenario): the value range, the scenario limit, the unit and the doc string. The vocabulary
// is mm::control's (mm/control/fields.h), so the configs of mm::control and mm::sim declare their
// own fields with it and the scenario schema (scenario_fields.h) calls those declarations; the
// reader checks them, the writer ignores them, the JSON Schema and the reference doc print them.
#pragma once

#include "mm/control/fields.h"

namespace mm::scenario::detail {

using control::Between;
using control::IntSpec;
using control::kAny;
using control::kNonNegative;
using control::kPositive;
using control::kPositiveOrInf;
using control::Limit;
using control::ListSpec;
using control::NumberSpec;
using control::Range;
using control::RuleError;
using control::ValueCheck;
using control::VectorSpec;

}  // namespace mm::scenario::detail
