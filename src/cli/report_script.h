// tools/report.py, which turns a reproduce's runs.csv and run folders into report.md with the
// paper's numbers beside ours and the plots (matplotlib).
#pragma once

#include <string>

namespace mm::cli {

struct ReportInputs {
  std::string python;  ///< interpreter; "" : $MMSIM_PYTHON, else /usr/bin/python3
  std::string script;  ///< tools/report.py
  std::string out_dir, scenarios_dir;
  double wall_s = 0.0;  ///< of the runs
  int jobs = 0;         ///< worker threads used
  std::string seeds;    ///< "1,2,3"
  std::string command_line;
};

/// tools_dir/report.py; throws std::runtime_error if it is not there (checked before any run).
std::string ReportScript(const std::string& tools_dir);

/// Runs the script (the machine's CPU model and the MuJoCo and mmsim versions added); returns
/// whether it succeeded, after printing the command on stderr if it did not.
bool RunReportScript(const ReportInputs& in);

}  // namespace mm::cli
