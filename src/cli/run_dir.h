// A run's output folder, built in a hidden sibling and renamed into place when the run ends, so
// that OUT/<name>/ only ever holds the files of one run:
//   - a finished run replaces OUT/<name>/ (an earlier run's folder) as a whole;
//   - a failed run (exit 1) replaces it too, holding only scenario.yaml and error.txt: the
//     folder then says what happened last, the failing input can be repeated
//     (mmsim run OUT/<name>/scenario.yaml), and no older metrics.csv sits beside it;
//   - an interrupted run (SIGINT, SIGTERM) leaves nothing: its hidden folder is removed and
//     the earlier run's folder is untouched.
#pragma once

#include <string>

#include "mm/scenario/scenario.h"

namespace mm::cli {

class RunDir {
 public:
  /// Removes hidden folders of this name left by killed mmsim processes, creates
  /// OUT/.<name>.tmp-<pid>-<n>/ and writes the effective scenario there. Throws
  /// std::runtime_error naming the folder if it cannot.
  RunDir(const std::string& out_root, const scenario::Scenario& s);
  /// Without Commit: removes the hidden folder and everything in it.
  ~RunDir();
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;

  const std::string& temp_dir() const { return temp_; }    ///< where the run writes
  const std::string& final_dir() const { return final_; }  ///< OUT/<name>
  /// Whether OUT/<name>/ held an earlier run when this one started.
  bool had_previous() const { return had_previous_; }

  /// The run finished: its folder replaces OUT/<name>/.
  void Commit();
  /// The run failed with `error`: all but scenario.yaml removed, error.txt added, then Commit.
  void CommitFailed(const std::string& error);

 private:
  std::string temp_, final_;
  bool had_previous_ = false;
  bool committed_ = false;
};

}  // namespace mm::cli
