#include "mm/scenario/study/study_run.h"

#include <algorithm>

#include "mm/scenario/experiment/runner.h"

namespace mm::scenario {

std::vector<TrialResult> RunStudyTrials(const Study& study, int first, int count, int threads) {
  std::vector<TrialResult> results;
  std::vector<Scenario> scenarios;
  for (int i = std::max(0, first); i < std::min(study.trials, first + count); ++i) {
    const TrialDraw draw = DrawTrial(study, i);
    TrialResult r;
    r.index = i;
    r.seed = draw.seed;
    r.scenario = TrialScenario(study, draw);
    scenarios.push_back(r.scenario);
    results.push_back(std::move(r));
  }
  std::vector<Metrics> metrics = RunAllMetrics(scenarios, threads);
  for (std::size_t k = 0; k < results.size(); ++k) results[k].metrics = std::move(metrics[k]);
  return results;
}

}  // namespace mm::scenario
