#include "commands.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include <mujoco/mujoco.h>

#include "mm/scenario/csv.h"
#include "mm/scenario/runner.h"
#include "mm/scenario/scenario.h"
#include "progress.h"

#ifndef MMSIM_VERSION
#define MMSIM_VERSION "0.1.0"
#endif
#define MMSIM_VERSION_STRING MMSIM_VERSION

namespace mm::cli {
namespace {

namespace fs = std::filesystem;
using scenario::RunSummary;
using scenario::Scenario;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// "412x real time"; sim/wall are both seconds.
std::string RealTimeFactor(double sim_s, double wall_s) {
  return wall_s > 0.0 && sim_s > 0.0 ? Format("%.0fx", sim_s / wall_s) : "-";
}

// Creates OUT/<name>/ and writes the effective scenario there before the run, so even a run
// that fails leaves the exact input that produced it.
std::string PrepareRunDir(const std::string& out_dir, const Scenario& s) {
  const fs::path dir = fs::path(out_dir) / s.name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder '" + dir.string() + "': " + ec.message());
  }
  scenario::WriteFileAtomically((dir / "scenario.yaml").string(), scenario::ToYaml(s));
  return dir.string();
}

void PrintSummary(const RunSummary& r) {
  std::printf("%s: %.1f s simulated in %.2f s wall (%s real time), %ld ticks, %ld QP failures\n",
              r.name.c_str(), r.sim_time_s, r.wall_time_s,
              RealTimeFactor(r.sim_time_s, r.wall_time_s).c_str(), r.ticks, r.qp_failures);
  if (!r.metrics.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [name, value] : r.metrics) rows.push_back({name, FormatValue(value)});
    std::printf("\n%s\n", Table({"metric", "value"}, rows, "  ").c_str());
  }
  if (!r.out_dir.empty()) std::printf("Outputs: %s/\n", r.out_dir.c_str());
}

// ---- suite ------------------------------------------------------------------------------------

enum class JobState { kPending, kRunning, kOk, kBadFile, kFailed };

struct Job {
  std::string file;
  std::string out_root;  // the run goes to out_root/<name>/
  std::string label;     // how progress lines name it ("" : the scenario's name)
  bool video = false;    // record out_root/<name>/video.mp4
  std::optional<Scenario> scenario;
  std::string error;  // load or run failure, one line
  RunSummary summary;
  std::atomic<JobState> state{JobState::kPending};
  std::atomic<double> progress{0.0};  // fraction of the duration simulated
  bool reported = false;              // its result line was printed (main thread only)
  long video_frames = 0;
  double video_render_s = 0.0;
  const std::string& Label() const { return label.empty() ? scenario->name : label; }
};

std::vector<std::string> FindScenarioFiles(const std::string& dir, bool recursive) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw scenario::ScenarioError(dir + ": expected a folder of *.yaml scenario files", dir, 0, 0,
                                  "");
  }
  std::vector<std::string> files;
  auto add = [&](const fs::directory_entry& e) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
  } else {
    for (const auto& e : fs::directory_iterator(dir)) add(e);
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw scenario::ScenarioError(
        dir + ": no *.yaml scenario files" + (recursive ? "" : " (try --recursive)"), dir, 0, 0,
        "");
  }
  return files;
}

// The metrics shown in the suite table: the paper's headline numbers when present.
std::vector<std::string> KeyMetrics(const std::vector<std::unique_ptr<Job>>& jobs) {
  const std::vector<std::string> preferred = {"rms_pos_err_mm", "rms_ori_err_rad", "mean_effort",
                                              "qp_failures"};
  std::vector<std::string> available;
  for (const auto& job : jobs) {
    if (job->state != JobState::kOk) continue;
    for (const auto& m : job->summary.metrics) {
      if (std::find(available.begin(), available.end(), m.first) == available.end()) {
        available.push_back(m.first);
      }
    }
  }
  std::vector<std::string> out;
  for (const std::string& name : preferred) {
    if (std::find(available.begin(), available.end(), name) != available.end()) {
      out.push_back(name);
    }
  }
  for (std::size_t i = 0; out.empty() && i < available.size() && i < 4; ++i) {
    out.push_back(available[i]);
  }
  return out;
}

std::optional<double> FindMetric(const scenario::Metrics& metrics, const std::string& name) {
  for (const auto& m : metrics) {
    if (m.first == name) return m.second;
  }
  return std::nullopt;
}

const char* StateName(JobState s) {
  switch (s) {
    case JobState::kPending:
      return "pending";
    case JobState::kRunning:
      return "running";
    case JobState::kOk:
      return "ok";
    case JobState::kBadFile:
      return "bad file";
    case JobState::kFailed:
      return "FAILED";
  }
  return "?";
}

// suite_summary.csv: one row per scenario, every metric any run produced (blank if absent).
void WriteSuiteCsv(const std::string& path, const std::vector<std::unique_ptr<Job>>& jobs) {
  std::vector<std::string> names;
  for (const auto& job : jobs) {
    for (const auto& m : job->summary.metrics) {
      if (std::find(names.begin(), names.end(), m.first) == names.end()) names.push_back(m.first);
    }
  }
  std::string text = "name,file,status,wall_time_s,sim_time_s";
  for (const std::string& n : names) text += "," + n;
  text += "\n";
  char buf[scenario::kMaxNumberChars];
  auto number = [&](double v) { return std::string(buf, scenario::FormatCsvNumber(v, buf)); };
  auto quoted = [](std::string s) {  // RFC 4180: double the quotes
    for (std::size_t i = s.find('"'); i != std::string::npos; i = s.find('"', i + 2)) {
      s.insert(i, 1, '"');
    }
    return "\"" + s + "\"";
  };
  for (const auto& job : jobs) {
    const std::string name = job->scenario ? job->scenario->name : "";
    text += quoted(name) + "," + quoted(job->file) + "," + StateName(job->state) + ",";
    const bool ran = job->state == JobState::kOk;
    text += (ran ? number(job->summary.wall_time_s) : "") + "," +
            (ran ? number(job->summary.sim_time_s) : "");
    for (const std::string& n : names) {
      const auto v = FindMetric(job->summary.metrics, n);
      text += "," + (v ? number(*v) : "");
    }
    text += "\n";
  }
  scenario::WriteFileAtomically(path, text);
}

// Loads `file` into a new job (a bad file is reported at once and marked kBadFile). Names must
// be unique within one out_root (each run needs its own folder).
std::unique_ptr<Job> LoadJob(const std::string& file, const std::vector<std::string>& overrides,
                             const std::string& out_root,
                             std::map<std::string, std::string>* name_to_file) {
  auto job = std::make_unique<Job>();
  job->file = file;
  job->out_root = out_root;
  try {
    job->scenario = scenario::LoadScenarioFile(file, overrides);
    const auto [it, inserted] =
        name_to_file->emplace(out_root + "/" + job->scenario->name, file);
    if (!inserted) {
      throw scenario::ScenarioError(file + ": name: '" + job->scenario->name +
                                        "' is also the name of " + it->second +
                                        " (each run needs its own output folder)",
                                    file, 0, 0, "name");
    }
  } catch (const scenario::ScenarioError& e) {
    job->error = e.what();
    job->state = JobState::kBadFile;
    std::fprintf(stderr, "%s\n", e.what());
  }
  return job;
}

// Runs the loaded jobs on `jobs` threads (0: the hardware's). The main thread prints one line
// per finished run and redraws the status line; workers share nothing but their Job.
void RunPool(const std::vector<std::unique_ptr<Job>>& jobs, int jobs_wanted, bool progress,
             const VideoOptions& video_options, const std::string& out_dir) {
  std::vector<Job*> runnable;
  for (auto& job : jobs) {
    if (job->state == JobState::kPending) runnable.push_back(job.get());
  }
  int jobs_n =
      jobs_wanted > 0 ? jobs_wanted : static_cast<int>(std::thread::hardware_concurrency());
  jobs_n = std::max(1, std::min<int>(jobs_n, static_cast<int>(runnable.size())));

  const auto suite_start = Clock::now();
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < runnable.size(); i = next++) {
      Job& job = *runnable[i];
      job.state = JobState::kRunning;
      // Each run owns its World and controller, so runs share nothing but this Job slot.
      try {
        scenario::RunOptions options;
        options.out_dir = PrepareRunDir(job.out_root, *job.scenario);
        options.progress = [&job](double t, double duration) {
          job.progress = duration > 0 ? t / duration : 1.0;
        };
        // The renderer's GL context lives in this worker thread, as the run does.
        std::unique_ptr<VideoObserver> video;
        if (job.video) {
          VideoOptions v = video_options;
          v.path = (fs::path(options.out_dir) / "video.mp4").string();
          video = std::make_unique<VideoObserver>(v);
          options.observer = video.get();
        }
        job.summary = scenario::RunScenario(*job.scenario, options);
        if (video) {
          job.video_frames = video->frames();
          job.video_render_s = video->render_seconds();
        }
        job.state = JobState::kOk;
      } catch (const std::exception& e) {
        job.error = e.what();
        job.state = JobState::kFailed;
      } catch (...) {
        job.error = "unknown exception";
        job.state = JobState::kFailed;
      }
    }
  };
  std::vector<std::thread> threads;
  if (!runnable.empty()) {
    std::printf("Running %zu scenarios on %d threads into %s/\n", runnable.size(), jobs_n,
                out_dir.c_str());
    std::fflush(stdout);
  }
  for (int i = 0; i < jobs_n && !runnable.empty(); ++i) threads.emplace_back(worker);

  // The main thread owns the terminal: it prints each result once and redraws the status.
  ProgressLine line(progress && IsTerminal(stderr));
  std::size_t finished = 0;
  const std::size_t total = runnable.size();
  auto report_finished = [&] {
    for (Job* job : runnable) {
      const JobState st = job->state;
      if (job->reported || (st != JobState::kOk && st != JobState::kFailed)) continue;
      job->reported = true;
      ++finished;
      line.Clear();
      if (st == JobState::kOk) {
        std::printf("[%zu/%zu] ok      %s  (%.1f s wall%s)\n", finished, total,
                    job->Label().c_str(), job->summary.wall_time_s,
                    job->video ? Format(", video %ld frames", job->video_frames).c_str() : "");
        std::fflush(stdout);
      } else {
        std::fprintf(stderr, "[%zu/%zu] FAILED  %s: %s\n", finished, total,
                     job->Label().c_str(), job->error.c_str());
      }
    }
  };
  while (finished < total) {
    report_finished();
    if (line.enabled() && finished < total) {
      std::string status =
          Format("suite  %zu/%zu done  %.0f s", finished, total, SecondsSince(suite_start));
      int shown = 0;
      for (Job* job : runnable) {
        if (job->state != JobState::kRunning) continue;
        if (++shown > 4) {
          status += "  ...";
          break;
        }
        status += Format("  | %s %.0f%%", job->Label().c_str(), 100.0 * job->progress);
      }
      line.Update(status, true);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& t : threads) t.join();
  report_finished();
  line.Clear();
}

void CheckCameraOrThrowUsage(const std::string& camera, const Scenario& s) {
  try {
    CheckCamera(camera, s);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--camera: ") + e.what());
  }
}

// Every run shares the robot's MJCF, whose cameras are the choices; the scene adds none.
void CheckCameraOfFirstScenario(const std::string& camera,
                                const std::vector<std::unique_ptr<Job>>& jobs) {
  for (const auto& job : jobs) {
    if (job->scenario) return CheckCameraOrThrowUsage(camera, *job->scenario);
  }
}

}  // namespace

int RunCommand(const RunArgs& args) {
  const Scenario s = scenario::LoadScenarioFile(args.file, args.overrides);
  if (!args.video.path.empty()) {
    CheckVideoSupport();
    CheckCameraOrThrowUsage(args.video.camera, s);
  }
  scenario::RunOptions options;
  options.out_dir = PrepareRunDir(args.out_dir, s);

  ProgressLine line(args.progress && IsTerminal(stderr));
  const auto start = Clock::now();
  if (line.enabled()) {
    options.progress = [&](double t, double duration) {
      const double wall = SecondsSince(start);
      line.Update(Format("%s  %.1f/%.1f s  [%.0f%%]  %s real time", s.name.c_str(), t, duration,
                         duration > 0 ? 100.0 * t / duration : 100.0,
                         RealTimeFactor(t, wall).c_str()));
    };
  }
  std::unique_ptr<VideoObserver> video;
  if (!args.video.path.empty()) {
    video = std::make_unique<VideoObserver>(args.video);
    options.observer = video.get();
  }
  const RunSummary summary = scenario::RunScenario(s, options);
  line.Clear();
  PrintSummary(summary);
  if (video) {
    const double fps = video->render_seconds() > 0 ? video->frames() / video->render_seconds() : 0;
    std::printf("Video: %s (%ld frames at %g fps, %dx%d, camera %s; rendering %.1f frames/s)\n",
                args.video.path.c_str(), video->frames(), args.video.fps, args.video.width,
                args.video.height, args.video.camera.c_str(), fps);
  }
  return kExitOk;
}

int SuiteCommand(const SuiteArgs& args) {
  if (args.video) CheckVideoSupport();
  const std::vector<std::string> files = FindScenarioFiles(args.dir, args.recursive);

  // Load everything first: a bad file is reported at once, before minutes of running.
  std::vector<std::unique_ptr<Job>> jobs;
  std::map<std::string, std::string> name_to_file;
  for (const std::string& file : files) {
    jobs.push_back(LoadJob(file, args.overrides, args.out_dir, &name_to_file));
    jobs.back()->video = args.video;
  }
  if (args.video) CheckCameraOfFirstScenario(args.video_options.camera, jobs);
  const auto suite_start = Clock::now();
  RunPool(jobs, args.jobs, args.progress, args.video_options, args.out_dir);
  std::size_t runnable = 0;
  for (const auto& job : jobs) runnable += job->state != JobState::kBadFile;

  // Summary table.
  const std::vector<std::string> metrics = KeyMetrics(jobs);
  std::vector<std::string> header = {"scenario", "status", "wall_s", "real_time"};
  header.insert(header.end(), metrics.begin(), metrics.end());
  std::vector<std::vector<std::string>> rows;
  int bad_files = 0, failed = 0;
  for (const auto& job : jobs) {
    const JobState st = job->state;
    bad_files += st == JobState::kBadFile;
    failed += st == JobState::kFailed;
    const std::string name =
        job->scenario ? job->scenario->name : fs::path(job->file).stem().string();
    std::vector<std::string> row = {name, StateName(st)};
    if (st == JobState::kOk) {
      row.push_back(Format("%.2f", job->summary.wall_time_s));
      row.push_back(RealTimeFactor(job->summary.sim_time_s, job->summary.wall_time_s));
      for (const std::string& m : metrics) {
        const auto v = FindMetric(job->summary.metrics, m);
        row.push_back(v ? FormatValue(*v) : "-");
      }
    }
    rows.push_back(std::move(row));
  }
  std::printf("\n%s\n", Table(header, rows).c_str());
  std::printf("%zu scenarios: %zu ok, %d failed, %d bad files; %.1f s wall\n", jobs.size(),
              jobs.size() - failed - bad_files, failed, bad_files, SecondsSince(suite_start));
  if (runnable > 0) {
    std::error_code ec;
    fs::create_directories(args.out_dir, ec);
    const std::string csv = (fs::path(args.out_dir) / "suite_summary.csv").string();
    WriteSuiteCsv(csv, jobs);
    std::printf("Outputs: %s/ (summary: %s)\n", args.out_dir.c_str(), csv.c_str());
  }
  if (failed > 0) return kExitRunFailed;
  if (bad_files > 0) return kExitUsage;
  return kExitOk;
}

// ---- sweep -------------------------------------------------------------------------------------

namespace {

// Splits "a,b,[1,2],c" at the commas outside brackets and braces.
std::vector<std::string> SplitValues(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// A run-name-safe form of a value: letters, digits, '.', '-' kept, the rest '_'.
std::string NamePart(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-';
    out += ok ? c : '_';
  }
  return out;
}

}  // namespace

std::vector<SweepPoint> SweepGrid(const std::vector<std::string>& params) {
  std::vector<SweepPoint> grid(1);
  for (const std::string& param : params) {
    const auto eq = param.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--param " + param + ": expected KEY=v1,v2,...");
    }
    const std::string key = param.substr(0, eq);
    std::vector<std::string> values = SplitValues(param.substr(eq + 1));
    for (const std::string& v : values) {
      if (v.empty()) throw std::invalid_argument("--param " + param + ": empty value");
    }
    const auto dot = key.rfind('.');
    const std::string short_key = dot == std::string::npos ? key : key.substr(dot + 1);
    std::vector<SweepPoint> next;
    for (const SweepPoint& point : grid) {
      for (const std::string& v : values) {
        SweepPoint p = point;
        p.keys.push_back(key);
        p.values.push_back(v);
        p.suffix += "_" + NamePart(short_key) + "-" + NamePart(v);
        next.push_back(std::move(p));
      }
    }
    grid = std::move(next);
  }
  return grid;
}

int SweepCommand(const SweepArgs& args) {
  if (args.params.empty()) throw std::invalid_argument("sweep: give at least one --param");
  const std::vector<SweepPoint> grid = SweepGrid(args.params);
  // The base scenario first: a bad file or override is reported before any run.
  const Scenario base = scenario::LoadScenarioFile(args.file, args.overrides);
  const std::string root = (fs::path(args.out_dir) / base.name).string();
  std::vector<std::unique_ptr<Job>> jobs;
  std::map<std::string, std::string> name_to_file;
  for (const SweepPoint& point : grid) {
    std::vector<std::string> overrides = args.overrides;
    for (std::size_t i = 0; i < point.keys.size(); ++i) {
      overrides.push_back(point.keys[i] + "=" + point.values[i]);
    }
    overrides.push_back("name=" + base.name + point.suffix);
    jobs.push_back(LoadJob(args.file, overrides, root, &name_to_file));
  }
  // A grid value the schema refuses is a usage error: report it (LoadJob printed it) and run
  // nothing.
  for (const auto& job : jobs) {
    if (job->state == JobState::kBadFile) return kExitUsage;
  }
  const auto start = Clock::now();
  RunPool(jobs, args.jobs, args.progress, VideoOptions{}, root);

  // sweep.csv and the table.
  std::vector<std::string> names;
  for (const auto& job : jobs) {
    for (const auto& m : job->summary.metrics) {
      if (std::find(names.begin(), names.end(), m.first) == names.end()) names.push_back(m.first);
    }
  }
  char buf[scenario::kMaxNumberChars];
  auto number = [&](double v) { return std::string(buf, scenario::FormatCsvNumber(v, buf)); };
  auto quoted = [](std::string text) {  // RFC 4180
    for (std::size_t i = text.find('"'); i != std::string::npos; i = text.find('"', i + 2)) {
      text.insert(i, 1, '"');
    }
    return "\"" + text + "\"";
  };
  std::string csv;
  for (const std::string& key : grid.front().keys) csv += quoted(key) + ",";
  csv += "name,status,wall_time_s";
  for (const std::string& n : names) csv += "," + n;
  csv += "\n";
  std::vector<std::string> shown = {"rms_pos_err_mm", "rms_ori_err_rad", "mean_manipulability",
                                    "min_clearance_m", "qp_failures"};
  shown.erase(std::remove_if(shown.begin(), shown.end(),
                             [&](const std::string& n) {
                               return std::find(names.begin(), names.end(), n) == names.end();
                             }),
              shown.end());
  std::vector<std::string> header;
  for (const std::string& key : grid.front().keys) header.push_back(key);
  header.push_back("status");
  header.insert(header.end(), shown.begin(), shown.end());
  std::vector<std::vector<std::string>> rows;
  int failed = 0, bad_files = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = *jobs[i];
    failed += job.state == JobState::kFailed;
    bad_files += job.state == JobState::kBadFile;
    const bool ok = job.state == JobState::kOk;
    std::vector<std::string> row;
    for (const std::string& v : grid[i].values) {
      csv += quoted(v) + ",";
      row.push_back(v);
    }
    csv += quoted(base.name + grid[i].suffix) + "," + StateName(job.state) + "," +
           (ok ? number(job.summary.wall_time_s) : "");
    for (const std::string& n : names) {
      const auto v = FindMetric(job.summary.metrics, n);
      csv += "," + (v ? number(*v) : "");
    }
    csv += "\n";
    row.push_back(StateName(job.state));
    for (const std::string& n : shown) {
      const auto v = ok ? FindMetric(job.summary.metrics, n) : std::nullopt;
      row.push_back(v ? FormatValue(*v) : "-");
    }
    rows.push_back(std::move(row));
  }
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + root + "': " + ec.message());
  const std::string csv_path = (fs::path(root) / "sweep.csv").string();
  scenario::WriteFileAtomically(csv_path, csv);
  std::printf("\n%s\n", Table(header, rows).c_str());
  std::printf("%zu grid points: %zu ok, %d failed, %d bad; %.1f s wall\nSweep table: %s\n",
              jobs.size(), jobs.size() - failed - bad_files, failed, bad_files,
              SecondsSince(start), csv_path.c_str());
  if (failed > 0) return kExitRunFailed;
  if (bad_files > 0) return kExitUsage;
  return kExitOk;
}

// ---- reproduce ---------------------------------------------------------------------------------

namespace {

// One line of /proc/cpuinfo-style "key : value" text, or "".
std::string CpuModel() {
  std::FILE* f = std::fopen("/proc/cpuinfo", "r");
  if (f == nullptr) return "";
  char buf[512];
  std::string model;
  while (model.empty() && std::fgets(buf, sizeof buf, f)) {
    const std::string l(buf);
    if (l.rfind("model name", 0) == 0) {
      const auto colon = l.find(':');
      if (colon != std::string::npos) model = l.substr(colon + 2);
    }
  }
  std::fclose(f);
  while (!model.empty() && (model.back() == '\n' || model.back() == ' ')) model.pop_back();
  return model;
}

std::string Quoted(std::string s) {  // RFC 4180
  for (std::size_t i = s.find('"'); i != std::string::npos; i = s.find('"', i + 2)) {
    s.insert(i, 1, '"');
  }
  return "\"" + s + "\"";
}

// Shell-quotes one argument for std::system.
std::string ShellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string DefaultPython() {
  if (const char* env = std::getenv("MMSIM_PYTHON"); env != nullptr && *env != '\0') return env;
  // Debian's interpreter has python3-matplotlib; a pyenv python3 on PATH may not.
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

}  // namespace

// The Fig. 10 grid: both formulations, w from 0 (the normalisation) to 1e4. The paper gives no
// values of w; in our units (the linear term w dt grad m' B u with m ~ 0.3) the Objective form
// starts to trade tracking for MI above w ~ 100, so the grid spans 0 .. 1e4.
const std::vector<std::string> kFig10Grid = {
    "controller.manipulability.mode=objective,constraint",
    "controller.manipulability.weight=0,10,100,300,1000,3000,10000"};

int ReproduceCommand(const ReproduceArgs& args) {
  if (args.video) CheckVideoSupport();
  const std::string source = MMSIM_SOURCE_DIR;
  const std::string scen_dir =
      args.scenarios_dir.empty() ? source + "/scenarios/paper" : args.scenarios_dir;
  const std::string tools_dir = args.tools_dir.empty() ? source + "/tools" : args.tools_dir;
  const std::string python = args.python.empty() ? DefaultPython() : args.python;
  const std::string report_script = (fs::path(tools_dir) / "report.py").string();
  if (!fs::exists(report_script)) {
    throw std::runtime_error("reproduce: no report script " + report_script);
  }
  if (args.seeds.empty()) throw std::invalid_argument("reproduce: --seeds needs at least one seed");
  const std::vector<std::string> files = FindScenarioFiles(scen_dir, /*recursive=*/true);

  // Table scenarios (under a folder table*) once per seed, the paper averaging three runs;
  // every other scenario (the figures) once, with its own seed.
  std::vector<std::unique_ptr<Job>> jobs;
  std::vector<std::string> rel_files, groups;
  std::vector<long> job_seed;
  std::map<std::string, std::string> name_to_file;
  for (const std::string& file : files) {
    const std::string rel = fs::relative(file, scen_dir).generic_string();
    const bool table = rel.rfind("table", 0) == 0;
    if (table) {
      for (std::size_t k = 0; k < args.seeds.size(); ++k) {
        const std::uint64_t seed = args.seeds[k];
        std::vector<std::string> overrides = args.overrides;
        overrides.push_back("seed=" + std::to_string(seed));
        const std::string root = (fs::path(args.out_dir) / ("seed" + std::to_string(seed))).string();
        jobs.push_back(LoadJob(file, overrides, root, &name_to_file));
        Job& job = *jobs.back();
        job.video = args.video && k == 0;
        if (job.scenario) job.label = "seed" + std::to_string(seed) + "/" + job.scenario->name;
        rel_files.push_back(rel);
        groups.push_back("table");
        job_seed.push_back(static_cast<long>(seed));
      }
    } else if (rel.rfind("fig10", 0) == 0) {
      // Fig. 10 is a sweep: both formulations over the weights (see the scenario file).
      const std::string root = (fs::path(args.out_dir) / "figures").string();
      const std::string stem = fs::path(file).stem().string();
      for (const SweepPoint& point : SweepGrid(kFig10Grid)) {
        std::vector<std::string> overrides = args.overrides;
        for (std::size_t i = 0; i < point.keys.size(); ++i) {
          overrides.push_back(point.keys[i] + "=" + point.values[i]);
        }
        overrides.push_back("name=" + stem + point.suffix);
        jobs.push_back(LoadJob(file, overrides, root, &name_to_file));
        Job& job = *jobs.back();
        job.video = false;  // 14 runs of the same motion: no videos
        if (job.scenario) job.label = "figures/" + job.scenario->name;
        rel_files.push_back(rel);
        groups.push_back("figure");
        job_seed.push_back(job.scenario ? static_cast<long>(job.scenario->seed) : -1);
      }
    } else {
      const std::string root = (fs::path(args.out_dir) / "figures").string();
      jobs.push_back(LoadJob(file, args.overrides, root, &name_to_file));
      Job& job = *jobs.back();
      job.video = args.video;
      if (job.scenario) job.label = "figures/" + job.scenario->name;
      rel_files.push_back(rel);
      groups.push_back("figure");
      job_seed.push_back(job.scenario ? static_cast<long>(job.scenario->seed) : -1);
    }
  }

  if (args.video) CheckCameraOfFirstScenario(args.video_options.camera, jobs);
  const auto start = Clock::now();
  RunPool(jobs, args.jobs, args.progress, args.video_options, args.out_dir);
  const double wall = SecondsSince(start);

  // runs.csv: what ran where, for the report (paths relative to OUT).
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder '" + args.out_dir + "': " + ec.message());
  }
  char buf[scenario::kMaxNumberChars];
  auto number = [&](double v) { return std::string(buf, scenario::FormatCsvNumber(v, buf)); };
  std::string manifest =
      "name,group,seed,scenario,run_dir,status,wall_time_s,sim_time_s,video,error\n";
  int failed = 0, bad_files = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = *jobs[i];
    failed += job.state == JobState::kFailed;
    bad_files += job.state == JobState::kBadFile;
    const bool ok = job.state == JobState::kOk;
    const std::string name = job.scenario ? job.scenario->name : fs::path(job.file).stem().string();
    const std::string run_dir =
        job.scenario ? fs::relative(fs::path(job.out_root) / name, args.out_dir).generic_string()
                     : "";
    const bool has_video = ok && job.video && fs::exists(fs::path(job.out_root) / name / "video.mp4");
    manifest += Quoted(name) + "," + groups[i] + "," + std::to_string(job_seed[i]) + "," +
                Quoted(rel_files[i]) + "," + Quoted(run_dir) + "," + StateName(job.state) + "," +
                (ok ? number(job.summary.wall_time_s) : "") + "," +
                (ok ? number(job.summary.sim_time_s) : "") + "," +
                (has_video ? Quoted(run_dir + "/video.mp4") : "") + "," + Quoted(job.error) + "\n";
  }
  const std::string manifest_path = (fs::path(args.out_dir) / "runs.csv").string();
  scenario::WriteFileAtomically(manifest_path, manifest);
  std::printf("%zu runs: %zu ok, %d failed, %d bad files; %.1f s wall\n", jobs.size(),
              jobs.size() - failed - bad_files, failed, bad_files, wall);

  // The report: tables, figures, plots (tools/report.py; matplotlib for the plots).
  std::string seeds;
  for (std::uint64_t seed : args.seeds) seeds += (seeds.empty() ? "" : ",") + std::to_string(seed);
  const int jobs_n =
      args.jobs > 0 ? args.jobs : static_cast<int>(std::thread::hardware_concurrency());
  const std::string cmd =
      ShellQuoted(python) + " " + ShellQuoted(report_script) + " " + ShellQuoted(args.out_dir) +
      " --scenarios " + ShellQuoted(scen_dir) + " --wall-time " + Format("%.1f", wall) +
      " --jobs " + std::to_string(jobs_n) + " --seeds " + seeds + " --version " +
      ShellQuoted(MMSIM_VERSION_STRING) + " --mujoco " + ShellQuoted(mj_versionString()) +
      " --cpu " + ShellQuoted(CpuModel()) + " --command " + ShellQuoted(args.command_line);
  std::fflush(stdout);
  const int status = std::system(cmd.c_str());
  if (status != 0) {
    std::fprintf(stderr, "mmsim: error: the report script failed (%s)\n", cmd.c_str());
    return kExitRunFailed;
  }
  std::printf("Report: %s\n", (fs::path(args.out_dir) / "report.md").string().c_str());
  if (failed > 0) return kExitRunFailed;
  if (bad_files > 0) return kExitUsage;
  return kExitOk;
}

}  // namespace mm::cli
