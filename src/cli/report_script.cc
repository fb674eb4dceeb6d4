#include "report_script.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "mm/sim/world.h"
#include "progress.h"

#ifndef MMSIM_VERSION
#define MMSIM_VERSION "0.1.0"  // CMake passes project(VERSION)
#endif

namespace mm::cli {

namespace {

namespace fs = std::filesystem;

// The "model name" line of /proc/cpuinfo, or "".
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

std::string ReportScript(const std::string& tools_dir) {
  const std::string script = (fs::path(tools_dir) / "report.py").string();
  if (!fs::exists(script)) throw std::runtime_error("reproduce: no report script " + script);
  return script;
}

bool RunReportScript(const ReportInputs& in) {
  const std::string python = in.python.empty() ? DefaultPython() : in.python;
  const std::string cmd = ShellQuoted(python) + " " + ShellQuoted(in.script) + " " +
                          ShellQuoted(in.out_dir) + " --scenarios " +
                          ShellQuoted(in.scenarios_dir) + " --wall-time " +
                          Format("%.1f", in.wall_s) + " --jobs " + std::to_string(in.jobs) +
                          " --seeds " + in.seeds + " --version " + ShellQuoted(MMSIM_VERSION) +
                          " --mujoco " + ShellQuoted(sim::World::MujocoVersion()) + " --cpu " +
                          ShellQuoted(CpuModel()) + " --command " + ShellQuoted(in.command_line);
  std::fflush(stdout);
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "mmsim: error: the report script failed (%s)\n", cmd.c_str());
    return false;
  }
  return true;
}

}  // namespace mm::cli
