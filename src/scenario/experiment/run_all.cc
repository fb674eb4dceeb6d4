#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "mm/scenario/experiment/runner.h"

namespace mm::scenario {

std::vector<Metrics> RunAllMetrics(const std::vector<Scenario>& scenarios, int threads) {
  std::vector<Metrics> metrics(scenarios.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (std::size_t i = next++; i < scenarios.size(); i = next++) {
      try {
        metrics[i] = RunScenario(scenarios[i], RunOptions{}).metrics;
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = scenarios.size();  // stop handing out runs
      }
    }
  };
  const int n = std::clamp(threads, 1, std::max(1, static_cast<int>(scenarios.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return metrics;
}

}  // namespace mm::scenario
