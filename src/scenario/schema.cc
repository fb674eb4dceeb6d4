// Placeholder until the schema declaration lands (issue 10): an empty schema accepts anything.
#include "mm/scenario/schema.h"

namespace mm::scenario {

std::string ScenarioJsonSchema() { return "{}\n"; }

std::string ScenarioReferenceMarkdown() { return "# Scenario reference\n"; }

}  // namespace mm::scenario
