#include "mm/scenario/study_run.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "mm/scenario/runner.h"

namespace mm::scenario {

std::vector<TrialResult> RunStudyTrials(const Study& study, int first, int count, int threads) {
  std::vector<TrialResult> results;
  for (int i = std::max(0, first); i < std::min(study.trials, first + count); ++i) {
    const TrialDraw draw = DrawTrial(study, i);
    TrialResult r;
    r.index = i;
    r.seed = draw.seed;
    r.scenario = TrialScenario(study, draw);
    results.push_back(std::move(r));
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (std::size_t k = next++; k < results.size(); k = next++) {
      try {
        results[k].metrics = RunScenario(results[k].scenario, {}).metrics;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace mm::scenario
