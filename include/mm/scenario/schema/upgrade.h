// Rewriting a scenario file written for an older release to today's key names (`mmsim
// upgrade`), from the one table of renamed keys that the reader's errors also name. The text is
// edited in place, key by key, so that comments and layout stay; a rewrite that would not be
// exact is refused rather than guessed.
#pragma once

#include <string>
#include <vector>

namespace mm::scenario {

/// One key the upgrade renamed or moved.
struct KeyUpgrade {
  int line = 0;          ///< 1-based, of the old key in the old text
  int column = 0;        ///< 1-based
  std::string old_path;  ///< "task.trajectory.line_offset_m", list indices as in the file
  std::string new_path;  ///< "task.trajectory.line.offset_m"
};

struct UpgradedText {
  std::string text;                 ///< the upgraded file (the input when nothing changed)
  std::vector<KeyUpgrade> changes;  ///< in the order of the old text; empty: up to date
};

/// Renames every old key of the scenario file text `yaml` (`source` names it in messages).
/// Throws ScenarioError ("SOURCE:LINE:COL: key.path: ...") for a YAML syntax error and for a
/// key it cannot rewrite exactly: an old key beside its new one, a moved key whose value spans
/// block lines, a key where a line edit cannot remove it. The result parses to the input's tree
/// with the keys renamed (checked before returning: std::logic_error otherwise).
UpgradedText UpgradeScenarioText(const std::string& yaml, const std::string& source);

}  // namespace mm::scenario
