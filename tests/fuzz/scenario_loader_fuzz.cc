// Fuzzes the scenario loader: YAML text plus `--set` overrides, as `mmsim run FILE --set ...`
// passes them. The input is the YAML text; each of its lines that starts with "#--set " (a
// YAML comment, so the seeds are plain scenario files) also gives one override, the rest of
// the line, at most kMaxOverrides of them. A bad scenario must be a ScenarioError; anything
// else escaping, a crash or a sanitizer report is a bug. A scenario that loads must survive
// the round trip its run directory relies on: ToYaml of it loads back to the same YAML.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.h"
#include "mm/scenario/scenario.h"

namespace {

constexpr std::string_view kOverridePrefix = "#--set ";
constexpr std::size_t kMaxOverrides = 4;

std::vector<std::string> Overrides(std::string_view text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size() && out.size() < kMaxOverrides) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    if (line.substr(0, kOverridePrefix.size()) == kOverridePrefix) {
      out.emplace_back(line.substr(kOverridePrefix.size()));
    }
    begin = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> overrides = Overrides(yaml);
  mm::scenario::Scenario scenario;
  try {
    scenario = mm::scenario::LoadScenarioString(yaml, "fuzz.yaml", overrides);
  } catch (const mm::scenario::ScenarioError&) {
    return 0;
  }
  const std::string effective = mm::scenario::ToYaml(scenario);
  try {
    const mm::scenario::Scenario again = mm::scenario::LoadScenarioString(effective, "fuzz.yaml");
    MM_FUZZ_CHECK(mm::scenario::ToYaml(again) == effective);
  } catch (const mm::scenario::ScenarioError& e) {
    std::fprintf(stderr, "effective scenario does not load back: %s\n", e.what());
    MM_FUZZ_CHECK(false);
  }
  return 0;
}
