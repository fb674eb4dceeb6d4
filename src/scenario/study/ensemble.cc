// RunEnsemble: an ensemble study built in code and run by the study's own trial runner.
#include "mm/scenario/study/ensemble.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mm/scenario/study/study_run.h"

namespace mm::scenario {
namespace {

std::string Label(const std::vector<std::string>& variant, std::uint64_t seed, int p) {
  std::string label;
  for (const std::string& o : variant) label += o + " ";
  return label + "seed=" + std::to_string(seed) + " p=" + std::to_string(p);
}

}  // namespace

Study EnsembleStudy(const std::string& file, const std::vector<std::string>& overrides,
                    const StudyEnsemble& ensemble) {
  Study s;
  s.name = std::filesystem::path(file).stem().string();
  s.source = file;
  s.scenario_file = file;
  s.overrides = overrides;
  s.ensemble = ensemble;
  s.trials = ensemble.size();
  return s;
}

std::vector<EnsembleRun> RunEnsemble(const std::string& file,
                                     const std::vector<std::string>& overrides,
                                     const EnsembleSpec& spec) {
  const Study study = EnsembleStudy(file, overrides, spec);
  std::vector<EnsembleRun> runs;
  for (TrialResult& t : RunStudyTrials(study, 0, study.trials, spec.threads)) {
    const EnsembleMember m = MemberOf(spec, t.index);
    EnsembleRun run;
    run.variant = m.variant;
    run.seed = m.seed;
    run.perturbation = m.start;
    run.label = Label(spec.variants.empty() ? std::vector<std::string>{}
                                            : spec.variants[static_cast<std::size_t>(m.variant)],
                      m.seed, m.start);
    run.metrics = std::move(t.metrics);
    runs.push_back(std::move(run));
  }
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
