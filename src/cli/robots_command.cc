// mmsim robots / mmsim robot check DIR / mmsim robot mjcf DIR: the robot files of
// models/robots (mm/scenario/robot/robot_file.h). A bad robot file is a ScenarioError at its
// file, line and key, which main() turns into exit code 2.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "exit_codes.h"
#include "mm/scenario/robot/robot_file.h"

namespace mm::cli {
namespace {

void Write(const std::string& text) {
  // A full disk or a closed pipe must not pass for a complete listing.
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    throw std::runtime_error("robots: cannot write to stdout");
  }
}

std::string Row(const scenario::RobotFile& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%-18s %-10s %4d %4d %4d  %-3s  %s\n", r.spec.name.c_str(),
                std::string(sim::ToString(r.spec.base.type)).c_str(), r.n_q(), r.n_u(), r.n_arm(),
                r.spec.ft_sensor.frame.empty() ? "no" : "yes", r.spec.doc.c_str());
  return line;
}

}  // namespace

Subcommand RegisterRobotsCommand(CLI::App& app) {
  auto reference = std::make_shared<bool>(false);
  CLI::App* robots =
      app.add_subcommand("robots", "List the robots of models/robots with their sizes");
  robots->add_flag("--reference", *reference,
                   "Print the Markdown reference of robot.yaml's keys instead (docs/robots.md)");
  return {robots, [reference] {
            if (*reference) {
              Write(scenario::RobotReferenceMarkdown());
              return kExitOk;
            }
            std::string out = "name               base        n_q  n_u  arm  FT   description\n";
            for (const std::string& name : scenario::RobotNames())
              out += Row(scenario::LoadRobot(name));
            Write(out);
            return kExitOk;
          }};
}

Subcommand RegisterRobotCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto mjcf = std::make_shared<bool>(false);
  CLI::App* robot =
      app.add_subcommand("robot", "Check a robot folder, or print its generated MJCF");
  robot->require_subcommand(1);
  CLI::App* check = robot->add_subcommand(
      "check", "Validate a robot folder (robot.yaml and its URDF); errors name file:line:key");
  check->add_option("DIR", *dir, "The robot's folder (or its robot.yaml)")->required();
  CLI::App* gen = robot->add_subcommand("mjcf", "Print the MJCF generated from a robot folder");
  gen->add_option("DIR", *dir, "The robot's folder (or its robot.yaml)")->required();
  gen->callback([mjcf] { *mjcf = true; });
  return {robot, [dir, mjcf] {
            const scenario::RobotFile r = scenario::LoadRobotFile(*dir);
            Write(*mjcf ? scenario::GeneratedMjcf(r) : "ok: " + Row(r));
            return kExitOk;
          }};
}

}  // namespace mm::cli
