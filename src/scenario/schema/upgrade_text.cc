#include "scenario/schema/upgrade_text.h"

namespace mm::scenario::detail {
namespace {

bool Blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// A '#' after a blank (or at a line start) starts a comment.
bool CommentAt(const std::string& text, std::size_t i) {
  return text[i] == '#' && (i == 0 || Blank(text[i - 1]) || text[i - 1] == '\n');
}

std::size_t QuotedEnd(const std::string& text, std::size_t begin) {
  const char quote = text[begin];
  for (std::size_t i = begin + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // the escaped character
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is a quote inside single quotes
        continue;
      }
      return i + 1;
    }
  }
  return std::string::npos;
}

std::size_t FlowEnd(const std::string& text, std::size_t begin) {
  int depth = 0;
  char previous = ' ';  // the last non-blank byte: a quote after it starts a quoted scalar
  for (std::size_t i = begin; i < text.size(); ++i) {
    const char c = text[i];
    if ((c == '"' || c == '\'') && (previous == '[' || previous == '{' || previous == ',' ||
                                    previous == ':' || previous == ' ')) {
      i = QuotedEnd(text, i);
      if (i == std::string::npos) return i;
      --i;
    } else if (CommentAt(text, i)) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && --depth == 0) {
      return i + 1;
    }
    if (i < text.size() && !Blank(text[i]) && text[i] != '\n') previous = text[i];
  }
  return std::string::npos;
}

}  // namespace

std::vector<std::size_t> LineStarts(const std::string& text) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts.push_back(i + 1);
  }
  return starts;
}

std::size_t OffsetOf(const std::vector<std::size_t>& lines, int line, int column) {
  if (line < 0 || static_cast<std::size_t>(line) >= lines.size() || column < 0) {
    return std::string::npos;
  }
  return lines[line] + static_cast<std::size_t>(column);
}

std::size_t ScanValueEnd(const std::string& text, std::size_t begin, bool in_flow) {
  if (begin >= text.size()) return std::string::npos;
  const char c = text[begin];
  if (c == '[' || c == '{') return FlowEnd(text, begin);
  if (c == '"' || c == '\'') return QuotedEnd(text, begin);
  if (c == '|' || c == '>') return std::string::npos;  // a block scalar spans lines
  std::size_t i = begin;
  while (i < text.size() && text[i] != '\n' && !(i > begin && CommentAt(text, i)) &&
         !(in_flow && (text[i] == ',' || text[i] == '}' || text[i] == ']'))) {
    ++i;
  }
  while (i > begin && Blank(text[i - 1])) --i;
  return i;
}

std::optional<TextEdit> RemoveFlowEntry(const std::string& text, std::size_t begin,
                                        std::size_t end) {
  // The comma before it ("prev, k: v" -> "prev"), so that removing two neighbours takes two
  // different commas; the one after it for a first entry ("{k: v, next" -> "{next").
  std::size_t before = begin;
  while (before > 0 && (Blank(text[before - 1]) || text[before - 1] == '\n')) --before;
  if (before > 0 && text[before - 1] == ',') return TextEdit{before - 1, end, ""};
  std::size_t after = end;
  while (after < text.size() && Blank(text[after])) ++after;
  if (after < text.size() && text[after] == ',') {
    ++after;
    while (after < text.size() && Blank(text[after])) ++after;
    return TextEdit{begin, after, ""};
  }
  return std::nullopt;
}

std::optional<TextEdit> RemoveBlockEntry(const std::string& text,
                                         const std::vector<std::size_t>& lines, int line,
                                         std::size_t begin, std::size_t end) {
  const std::size_t line_begin = lines[static_cast<std::size_t>(line)];
  for (std::size_t i = line_begin; i < begin; ++i) {
    if (!Blank(text[i])) return std::nullopt;  // "- key: v" starts a list item
  }
  std::size_t line_end = text.find('\n', end);
  if (line_end == std::string::npos) line_end = text.size();
  std::size_t rest = end;
  while (rest < line_end && Blank(text[rest])) ++rest;
  if (rest == line_end) {
    return TextEdit{line_begin, line_end < text.size() ? line_end + 1 : line_end, ""};
  }
  if (!CommentAt(text, rest)) return std::nullopt;
  std::string comment = text.substr(rest, line_end - rest);
  return TextEdit{line_begin, line_end, text.substr(line_begin, begin - line_begin) + comment};
}

}  // namespace mm::scenario::detail
