// The scenario schema as documents: a JSON Schema for editors and the reference for people.
// Both are generated from the one declaration of each section (src/scenario/schema/scenario_fields.h), so
// they cannot drift from what the loader accepts.
#pragma once

#include <string>

namespace mm::scenario {

/// A JSON Schema (draft 2020-12) of scenario files; `mmsim schema` prints it.
std::string ScenarioJsonSchema();

/// docs/scenario-reference.md: every key with its type, unit, range, default and doc string.
std::string ScenarioReferenceMarkdown();

}  // namespace mm::scenario
