// mmsim schema: the scenario schema as the scenario layer generates it, on stdout, so that an
// editor can validate scenario files (`mmsim schema > scenario.schema.json`).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "exit_codes.h"
#include "mm/scenario/schema/schema.h"

namespace mm::cli {

Subcommand RegisterSchemaCommand(CLI::App& app) {
  auto reference = std::make_shared<bool>(false);
  CLI::App* schema = app.add_subcommand(
      "schema", "Print the JSON Schema of scenario files (for editors) on stdout");
  schema->add_flag("--reference", *reference,
                   "Print the Markdown reference of every scenario key instead "
                   "(docs/scenario-reference.md)");
  return {schema, [reference] {
            const std::string text =
                *reference ? scenario::ScenarioReferenceMarkdown() : scenario::ScenarioJsonSchema();
            // A full disk or a closed pipe must not pass for a complete schema.
            if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
                std::fflush(stdout) != 0) {
              throw std::runtime_error("schema: cannot write to stdout");
            }
            return kExitOk;
          }};
}

}  // namespace mm::cli
