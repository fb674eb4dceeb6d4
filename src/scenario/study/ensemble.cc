#include "mm/scenario/study/ensemble.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "mm/scenario/experiment/runner.h"
#include "scenario/study/unit_uniform.h"

namespace mm::scenario {
namespace {

// A double in [-1, 1).
double Symmetric(std::mt19937_64& rng) { return 2.0 * UnitUniform(rng) - 1.0; }

std::string Label(const std::vector<std::string>& variant, std::uint64_t seed, int p) {
  std::string label;
  for (const std::string& o : variant) label += o + " ";
  return label + "seed=" + std::to_string(seed) + " p=" + std::to_string(p);
}

}  // namespace

void PerturbStart(std::uint64_t seed, int index, double dm, double drad, RobotStart* start) {
  if (index == 0) return;
  // One stream per (seed, index); the constant keeps the stream apart from the sim's noise.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), 0x9e3779b9u};
  std::mt19937_64 rng(seq);
  start->base.x() += dm * Symmetric(rng);
  start->base.y() += dm * Symmetric(rng);
  start->base.z() += drad * Symmetric(rng);
  for (int i = 0; i < 6; ++i) start->arm[i] += drad * Symmetric(rng);
}

std::vector<EnsembleRun> RunEnsemble(const std::string& file,
                                     const std::vector<std::string>& overrides,
                                     const EnsembleSpec& spec) {
  const std::vector<std::vector<std::string>> variants =
      spec.variants.empty() ? std::vector<std::vector<std::string>>{{}} : spec.variants;
  const int starts = std::max(1, spec.perturbations);
  // Every scenario is loaded (and so validated) before the first run.
  std::vector<Scenario> members;
  std::vector<EnsembleRun> runs;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (std::uint64_t seed : spec.seeds) {
      std::vector<std::string> o = overrides;
      o.insert(o.end(), variants[v].begin(), variants[v].end());
      o.push_back("seed=" + std::to_string(seed));
      const Scenario loaded = LoadScenarioFile(file, o);
      for (int p = 0; p < starts; ++p) {
        Scenario s = loaded;
        PerturbStart(seed, p, spec.perturbation_m, spec.perturbation_rad, &s.robot);
        members.push_back(std::move(s));
        EnsembleRun run;
        run.variant = static_cast<int>(v);
        run.seed = seed;
        run.perturbation = p;
        run.label = Label(variants[v], seed, p);
        runs.push_back(std::move(run));
      }
    }
  }

  std::vector<Metrics> metrics = RunAllMetrics(members, spec.threads);
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].metrics = std::move(metrics[i]);
  return runs;
}

std::optional<double> MetricOf(const EnsembleRun& run, const std::string& metric) {
  for (const auto& [name, value] : run.metrics) {
    if (name == metric) return value;
  }
  return std::nullopt;
}

Spread SpreadOf(const std::vector<EnsembleRun>& runs, const std::string& metric) {
  std::vector<double> values;
  Spread s;
  for (const EnsembleRun& run : runs) {
    const std::optional<double> v = MetricOf(run, metric);
    if (v && std::isfinite(*v)) {
      values.push_back(*v);
    } else {
      ++s.missing;
    }
  }
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(n);
  return s;
}

std::string FormatSpread(const std::string& metric, const Spread& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: min %.4g  median %.4g  max %.4g  mean %.4g  (n %d%s)",
                metric.c_str(), s.min, s.median, s.max, s.mean, s.n,
                s.missing ? (", " + std::to_string(s.missing) + " without a value").c_str() : "");
  return buf;
}

double FractionOf(const std::vector<EnsembleRun>& runs,
                  const std::function<bool(const EnsembleRun&)>& predicate) {
  if (runs.empty()) return 0.0;
  long hits = 0;
  for (const EnsembleRun& run : runs) hits += predicate(run);
  return static_cast<double>(hits) / static_cast<double>(runs.size());
}

}  // namespace mm::scenario
