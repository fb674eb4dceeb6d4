// Byte-level helpers of `mmsim upgrade` (internal to mm::scenario): where a YAML value ends in
// the text, and the edit that removes one entry of a flow or block map. They look at the text
// only; the caller knows from the parsed tree which map and value it edits.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mm::scenario::detail {

/// Replace text[begin, end) by `text`.
struct TextEdit {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::string text;
};

/// The offset of each line's first byte.
std::vector<std::size_t> LineStarts(const std::string& text);
/// The offset of (0-based) line, column; text.size() past the end.
std::size_t OffsetOf(const std::vector<std::size_t>& lines, int line, int column);

/// The end (one past) of the value starting at `begin`: a flow collection to its closing
/// bracket, a quoted scalar to its closing quote, a plain scalar to the end of its line, a
/// comment, or (in a flow map) a ',', '}' or ']'. npos when a bracket or quote never closes.
std::size_t ScanValueEnd(const std::string& text, std::size_t begin, bool in_flow);

/// Removes the entry text[begin, end) of a flow map with the comma before it (after it, for a
/// first entry); nullopt when there is none.
std::optional<TextEdit> RemoveFlowEntry(const std::string& text, std::size_t begin,
                                        std::size_t end);

/// Removes the entry text[begin, end) of a block map, whose key starts line `line`: its lines,
/// keeping a comment after it as a comment line; nullopt when something else shares them.
std::optional<TextEdit> RemoveBlockEntry(const std::string& text,
                                         const std::vector<std::size_t>& lines, int line,
                                         std::size_t begin, std::size_t end);

}  // namespace mm::scenario::detail
