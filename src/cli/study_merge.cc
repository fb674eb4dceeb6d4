#include "study_merge.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "exit_codes.h"
#include "mm/scenario/output/csv.h"
#include "mm/scenario/study/study.h"
#include "mm/scenario/study/study_summary.h"
#include "progress.h"
#include "results_table.h"
#include "study_manifest.h"

namespace mm::cli {
namespace {

namespace fs = std::filesystem;
using scenario::CsvQuoted;

const std::vector<std::string> kSummaryHeader = {
    "quantity", "n",   "passed", "rate", "wilson95_lo", "wilson95_hi", "min",
    "p05",      "p25", "p50",    "p75",  "p95",         "max",         "mean"};

// DIR itself when it holds study.json, else its one subfolder that does.
std::string ResolveStudyDir(const std::string& dir) {
  if (fs::exists(fs::path(dir) / "study.json")) return dir;
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "study.json")) found.push_back(e.path().string());
  }
  if (ec) throw UsageError("study merge: cannot read folder '" + dir + "': " + ec.message());
  if (found.size() == 1) return found.front();
  if (found.empty()) throw UsageError("study merge: '" + dir + "' holds no study (no study.json)");
  std::sort(found.begin(), found.end());
  std::string list;
  for (const std::string& f : found) list += " " + f;
  throw UsageError("study merge: '" + dir + "' holds several studies; name one:" + list);
}

struct Trial {
  TrialManifest manifest;
  std::string dir;
  std::string status;                      // ok, FAILED, torn, missing
  std::vector<std::string> names, values;  // metrics.csv's two lines
};

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

// The trial's metrics.csv (names have no commas, values are numbers), if it matches the
// manifest's hash.
bool ReadMetrics(Trial* t) {
  const std::string path = t->dir + "/metrics.csv";
  const std::string text = ReadFileText(path);
  if (text.empty() || Fnv1a64Hex(text) != t->manifest.metrics_hash) return false;
  std::istringstream in(text);
  std::string names, values;
  std::getline(in, names);
  std::getline(in, values);
  t->names = SplitCsvLine(names);
  t->values = SplitCsvLine(values);
  return t->names.size() == t->values.size();
}

// Every trial folder of `study_dir` with a readable manifest, by trial index.
void Collect(const std::string& study_dir, int trials, std::map<int, Trial>* out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(study_dir) / "trials", ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.empty() || name[0] == '.') continue;  // hidden: under way
    const auto m = ReadManifest(e.path().string());
    if (!m || m->trial < 0 || m->trial >= trials) continue;
    Trial t;
    t.manifest = *m;
    t.dir = e.path().string();
    if (m->status != "ok") {
      t.status = "FAILED";
    } else {
      t.status = ReadMetrics(&t) ? "ok" : "torn";
    }
    auto [it, inserted] = out->emplace(m->trial, t);
    if (inserted) continue;
    if (it->second.manifest.scenario_hash != t.manifest.scenario_hash) {
      throw UsageError("study merge: trial " + std::to_string(m->trial) +
                       " ran two different "
                       "scenarios (" +
                       it->second.dir + ", " + t.dir + ")");
    }
    if (it->second.status != "ok" && t.status == "ok") it->second = t;  // a rerun that finished
  }
}

struct Tables {
  CsvTable trials{{}}, summary{{}};
  std::vector<std::vector<std::string>> console;  // the summary's rows for stdout
};

// trials.csv: one row per trial; the draws' key paths, then the metrics, each in the order
// first seen. A trial's metric cells are its metrics.csv's own text.
CsvTable TrialsTable(const std::vector<Trial>& trials) {
  CsvTable table({"trial", "name", "seed", "status"});
  table.AddGroup({}, /*quote_names=*/true);
  table.AddGroup();
  for (const Trial& t : trials) {
    if (t.status == "missing") {  // nothing is known of it but its index
      table.AddRow({std::to_string(t.manifest.trial), "", "", "missing"});
      continue;
    }
    CsvTable::Named params, metrics;
    for (const auto& kv : t.manifest.values) params.emplace_back(kv.first, CsvQuoted(kv.second));
    for (std::size_t k = 0; k < t.names.size(); ++k) metrics.emplace_back(t.names[k], t.values[k]);
    table.AddRow({std::to_string(t.manifest.trial), t.manifest.name,
                  std::to_string(t.manifest.seed), t.status},
                 {std::move(params), std::move(metrics)});
  }
  return table;
}

// Each trial's metrics as numbers, for the predicates and the quantiles.
std::vector<scenario::Metrics> TrialMetrics(const std::vector<Trial>& trials) {
  std::vector<scenario::Metrics> values(trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    for (std::size_t k = 0; k < trials[i].names.size(); ++k) {
      values[i].emplace_back(trials[i].names[k], std::strtod(trials[i].values[k].c_str(), nullptr));
    }
  }
  return values;
}

// A pass rate with its Wilson interval: a row of summary.csv and one of the console table.
void AddRate(const std::string& what, long passed, long n, Tables* out) {
  const scenario::RateInterval r = scenario::Wilson95(passed, n);
  std::vector<std::string> row = {CsvQuoted(what),   std::to_string(n), std::to_string(passed),
                                  CsvNumber(r.rate), CsvNumber(r.lo),   CsvNumber(r.hi)};
  row.resize(kSummaryHeader.size());  // no quantiles
  out->summary.AddRow(std::move(row));
  out->console.push_back({what, std::to_string(passed) + "/" + std::to_string(n),
                          Format("%.1f %%  [%.1f, %.1f]", 100 * r.rate, 100 * r.lo, 100 * r.hi)});
}

// A metric's finite values over the trials: quantiles and mean.
void AddDistribution(const std::string& metric, const std::vector<scenario::Metrics>& values,
                     Tables* out) {
  std::vector<double> v;
  for (const scenario::Metrics& m : values) {
    const auto x = FindMetric(m, metric);
    if (x && std::isfinite(*x)) v.push_back(*x);
  }
  std::sort(v.begin(), v.end());
  double mean = 0;
  for (const double x : v) mean += x;
  mean = v.empty() ? NAN : mean / static_cast<double>(v.size());
  std::vector<std::string> row = {CsvQuoted(metric), std::to_string(v.size()), "", "", "", ""};
  for (const double q : {0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 1.0}) {
    row.push_back(CsvNumber(scenario::Quantile(v, q)));
  }
  row.push_back(CsvNumber(mean));
  out->summary.AddRow(std::move(row));
  out->console.push_back({metric, std::to_string(v.size()),
                          v.empty()
                              ? "-"
                              : Format("p05 %.4g  median %.4g  p95 %.4g  (min %.4g, max %.4g)",
                                       scenario::Quantile(v, 0.05), scenario::Quantile(v, 0.5),
                                       scenario::Quantile(v, 0.95), v.front(), v.back())});
}

// summary.csv: the rate of ok trials, each pass predicate's rate, each listed metric's spread.
Tables Build(const std::vector<Trial>& trials, const YAML::Node& record) {
  Tables out;
  out.trials = TrialsTable(trials);
  out.summary = CsvTable(kSummaryHeader);
  const long n = static_cast<long>(trials.size());
  long ok = 0;
  for (const Trial& t : trials) ok += t.status == "ok";
  AddRate("status == ok", ok, n, &out);
  const std::vector<scenario::Metrics> values = TrialMetrics(trials);
  for (const auto& kv : record["pass"]) {
    scenario::StudyPredicate p;
    std::string error;
    if (!scenario::ParseStudyPredicate(kv.first.as<std::string>(), kv.second.as<std::string>(), &p,
                                       &error)) {
      throw UsageError("study merge: study.json: pass." + kv.first.as<std::string>() + ": " +
                       error);
    }
    long passed = 0;
    for (const scenario::Metrics& m : values) passed += p.Holds(m);
    AddRate(p.name + ": " + p.text, passed, n, &out);
  }
  for (const auto& node : record["metrics"]) AddDistribution(node.as<std::string>(), values, &out);
  return out;
}

}  // namespace

MergeCounts MergeStudy(const std::vector<std::string>& dirs, const std::string& out_dir,
                       bool quiet) {
  if (dirs.empty()) throw UsageError("study merge: give at least one folder");
  std::vector<std::string> study_dirs;
  for (const std::string& d : dirs) study_dirs.push_back(ResolveStudyDir(d));
  const std::string record_text = ReadFileText(study_dirs.front() + "/study.json");
  for (const std::string& d : study_dirs) {
    if (ReadFileText(d + "/study.json") != record_text) {
      throw UsageError("study merge: " + d + " holds another study than " + study_dirs.front() +
                       " (their study.json differ)");
    }
  }
  YAML::Node record;
  try {
    record = YAML::Load(record_text);
  } catch (const YAML::Exception& e) {
    throw UsageError("study merge: " + study_dirs.front() + "/study.json is not valid: " + e.msg);
  }
  const int n = record["trials"].as<int>();
  const std::string name = record["study"].as<std::string>();
  std::map<int, Trial> found;
  for (const std::string& d : study_dirs) Collect(d, n, &found);

  MergeCounts counts;
  counts.trials = n;
  std::vector<Trial> trials;
  for (int i = 0; i < n; ++i) {
    auto it = found.find(i);
    Trial t;
    if (it != found.end()) {
      t = it->second;
    } else {
      t.status = "missing";
      t.manifest.trial = i;
    }
    counts.ok += t.status == "ok";
    counts.failed += t.status == "FAILED";
    counts.torn += t.status == "torn";
    counts.missing += t.status == "missing";
    if (t.status != "ok") {
      std::fprintf(stderr, "study %s: trial %d %s%s\n", name.c_str(), i, t.status.c_str(),
                   t.status == "FAILED" ? (": " + t.manifest.error).c_str()
                   : t.status == "torn"
                       ? " (metrics.csv does not match its manifest; rerun with --resume)"
                       : " (no trial folder with a manifest: rerun its shard with --resume)");
    }
    trials.push_back(std::move(t));
  }
  const Tables tables = Build(trials, record);
  const std::string target =
      out_dir.empty() ? study_dirs.front() : (fs::path(out_dir) / name).string();
  std::error_code ec;
  fs::create_directories(target, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + target + "': " + ec.message());
  if (!fs::exists(fs::path(target) / "study.json")) {
    scenario::WriteFileAtomically(target + "/study.json", record_text);
  }
  counts.table_path = target + "/trials.csv";
  counts.summary_path = target + "/summary.csv";
  tables.trials.Write(counts.table_path);
  tables.summary.Write(counts.summary_path);
  if (!quiet) {
    std::printf("\nStudy %s: %d trials, %d ok, %d failed, %d missing, %d torn\n%s", name.c_str(), n,
                counts.ok, counts.failed, counts.missing, counts.torn,
                Table({"quantity", "n", "value (Wilson 95 % interval)"}, tables.console).c_str());
    std::printf("Trials table: %s\nSummary: %s\n", counts.table_path.c_str(),
                counts.summary_path.c_str());
  }
  return counts;
}

}  // namespace mm::cli
