// The scenario keys renamed since a release (internal to mm::scenario): one table that both the
// reader (an old key is refused with an error naming its new name) and `mmsim upgrade` (which
// rewrites a file to the new names) read. Renaming a key means one row here, plus the rename
// in scenario_fields.h.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mm::scenario::detail {

/// One renamed key. Paths are dotted from the top of the file ("controller.obstacles.xi");
/// "[]" stands for any item of a list ("faults[].count"). The new path has the old one's
/// parent, followed by zero or more new sub-maps and the new key name: a key is renamed in its
/// map or moved down into a sub-map of it ("task.trajectory.line_offset_m" to
/// "task.trajectory.line.offset_m"); rename_table_test checks that every row has this shape.
struct KeyRename {
  const char* old_path;
  const char* new_path;
  const char* since;  ///< the last release whose files spell the key old_path
};

/// Every rename, oldest first.
const std::vector<KeyRename>& KeyRenames();

/// `path` with the list indices dropped: "faults[3].count" -> "faults[].count".
std::string GenericPath(std::string_view path);

/// The row whose old path is `path` (a reader path, indices allowed), or nullptr.
const KeyRename* FindKeyRename(std::string_view path);

/// The part of `new_path` below the old key's parent ("line.offset_m" for the trajectory's
/// line_offset_m; "xi_mps" for controller.obstacles.xi): what to write in the old key's place.
std::string NewKeyBelowParent(const KeyRename& rename);

/// The reader's message for `key`, not among `valid` in the map at `path` ("" at the top): a
/// renamed key names its new name and `mmsim upgrade`; any other gets a did-you-mean for a
/// near miss and the valid keys.
std::string UnknownKeyMessage(const std::string& key, const std::string& path,
                              const std::vector<std::string_view>& valid);

}  // namespace mm::scenario::detail
