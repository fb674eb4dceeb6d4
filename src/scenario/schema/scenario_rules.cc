// The cross-field rules of the scenario schema, each in this one place; scenario_fields.h
// attaches each to its section, and the reader reports a broken rule at the key it names.
#include <cmath>
#include <string>
#include <vector>

#include "scenario/schema/scenario_fields.h"

namespace mm::scenario::detail {

const std::vector<std::pair<std::string, control::ExtractionMethod>>& ExtractionChoices() {
  static const std::vector<std::pair<std::string, control::ExtractionMethod>> choices = {
      {"buckets", control::ExtractionMethod::kBuckets},
      {"clusters", control::ExtractionMethod::kClusters}};
  return choices;
}

// The whole trajectory within the longest run: its length is sampled in counts too (the video's
// desired path, in 20 ms steps, as an int).
RuleError LapsWithinLongestRun(const control::TrajectoryConfig& t) {
  if (t.laps * t.duration_s <= kMaxDurationS) return {};
  return {"laps", "expected laps * duration_s <= " + FormatNumber(kMaxDurationS) +
                      " s (scenario limit: the whole trajectory within the longest run), found " +
                      std::to_string(t.laps) + " * " + FormatNumber(t.duration_s) + " s"};
}

RuleError ScheduleTimesIncrease(const std::vector<WrenchStep>& schedule) {
  for (std::size_t i = 1; i < schedule.size(); ++i) {
    if (schedule[i].t_s > schedule[i - 1].t_s) continue;
    return {"wrench_schedule[" + std::to_string(i) + "].t_s",
            "expected t_s > " + FormatNumber(schedule[i - 1].t_s) +
                " (steps in increasing time), found " + FormatNumber(schedule[i].t_s)};
  }
  return {};
}

RuleError TableTopAboveSlab(const sim::TableConfig& t) {
  if (t.height_m > t.thickness_m) return {};
  return {"height_m", "expected height_m > thickness_m = " + FormatNumber(t.thickness_m) +
                          ", found " + FormatNumber(t.height_m)};
}

RuleError PerturbationNeedsBarrel(const sim::SceneConfig& e) {
  if (!e.perturbation.enabled || e.barrel.enabled) return {};
  return {"perturbation.enabled",
          "expected a barrel to perturb (environment.barrel.enabled: true), found no barrel"};
}

std::string DividesControlPeriod(double timestep_s) {
  const double ratio = sim::kControlPeriodS / timestep_s;
  const double substeps = std::round(ratio);
  if (substeps >= 1.0 && std::abs(ratio - substeps) <= 1e-9 * ratio) return "";
  return "a physics step that divides the control period " + FormatNumber(sim::kControlPeriodS) +
         " s (e.g. 0.001, 0.002, 0.004)";
}

}  // namespace mm::scenario::detail
