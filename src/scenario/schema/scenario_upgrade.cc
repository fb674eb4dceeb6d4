// UpgradeScenarioText: finds the old keys (key_renames.h) in the parsed file, then edits the
// text at their marks: a rename replaces the key's token; a move into a sub-map ("line_offset_m"
// to "line: {offset_m: ...}") replaces the first moved entry of a map by the new sub-map, in
// flow style, with the values' own text, and removes the others. The result is parsed again
// and compared with the input's tree, renamed, before it is returned.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scenario/schema/key_renames.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/schema/upgrade.h"
#include "scenario/schema/upgrade_text.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario {
namespace {

using detail::ChildPath;
using detail::IndexPath;
using detail::KeyRename;

// An old key found in the file.
struct Occurrence {
  const KeyRename* rename;
  std::string path;         // with the file's list indices
  std::string parent_path;  // the map holding it
  YAML::Node parent, key, value;
};

void Collect(const YAML::Node& n, const std::string& path, std::vector<Occurrence>* out) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) Collect(n[i], IndexPath(path, int(i)), out);
  }
  if (!n.IsMap()) return;
  for (const auto& kv : n) {  // *it is a temporary: copy the handles
    const YAML::Node key = kv.first, value = kv.second;
    if (!key.IsScalar()) continue;
    const std::string child = ChildPath(path, key.Scalar());
    if (const KeyRename* r = detail::FindKeyRename(child)) {
      out->push_back(Occurrence{r, child, path, n, key, value});
    }
    Collect(value, child, out);
  }
}

// The new name below the parent, split: {"line", "offset_m"} or {"xi_mps"}.
std::vector<std::string> NewSteps(const KeyRename& r) {
  std::vector<std::string> steps;
  const std::string below = detail::NewKeyBelowParent(r);
  std::size_t start = 0;
  for (std::size_t dot; (dot = below.find('.', start)) != std::string::npos; start = dot + 1) {
    steps.push_back(below.substr(start, dot - start));
  }
  steps.push_back(below.substr(start));
  return steps;
}

// Where the old key goes, with the file's list indices.
std::string NewPath(const Occurrence& o) {
  return ChildPath(o.parent_path, detail::NewKeyBelowParent(*o.rename));
}

// The line of a key named `name` in the map `m`, or 0.
int KeyLine(const YAML::Node& m, const std::string& name) {
  for (const auto& kv : m) {
    if (kv.first.IsScalar() && kv.first.Scalar() == name) return kv.first.Mark().line + 1;
  }
  return 0;
}

// ---- The edits --------------------------------------------------------------------------------

class Upgrader {
 public:
  Upgrader(const std::string& text, const std::string& source)
      : text_(text), source_(source), lines_(detail::LineStarts(text)) {}

  void Rename(const Occurrence& o, const std::string& new_name);
  // The occurrences (in text order) moving into the same new sub-map of one map.
  void Move(const std::vector<const Occurrence*>& group, const std::vector<std::string>& chain);
  std::string Apply();

 private:
  [[noreturn]] void Fail(const Occurrence& o, const std::string& message) const;
  std::size_t KeyBegin(const Occurrence& o) const;  // the token's first byte (at a quote)
  std::size_t ValueEnd(const Occurrence& o) const;
  std::string ValueText(const Occurrence& o) const;
  detail::TextEdit Removal(const Occurrence& o) const;

  const std::string& text_;
  const std::string& source_;
  std::vector<std::size_t> lines_;
  std::vector<detail::TextEdit> edits_;
  std::vector<const Occurrence*> edited_;  // which occurrence each edit is for
};

void Upgrader::Fail(const Occurrence& o, const std::string& message) const {
  const YAML::Mark m = o.key.Mark();
  throw ScenarioError(source_ + ":" + std::to_string(m.line + 1) + ":" +
                          std::to_string(m.column + 1) + ": " + o.path + ": " + message,
                      source_, m.line + 1, m.column + 1, o.path);
}

std::size_t Upgrader::KeyBegin(const Occurrence& o) const {
  const std::size_t at = detail::OffsetOf(lines_, o.key.Mark().line, o.key.Mark().column);
  const std::string& name = o.key.Scalar();
  const bool quoted = at < text_.size() && (text_[at] == '"' || text_[at] == '\'');
  if (at >= text_.size() || text_.compare(at + (quoted ? 1 : 0), name.size(), name) != 0) {
    Fail(o,
         "cannot find the key's text at its position (an escaped or multi-line key?); rename "
         "it to " +
             NewPath(o) + " by hand");
  }
  return at;
}

void Upgrader::Rename(const Occurrence& o, const std::string& new_name) {
  if (const int line = KeyLine(o.parent, new_name)) {
    Fail(o, "given beside its new name '" + new_name + "' (line " + std::to_string(line) +
                "): keep one of them");
  }
  const std::size_t at = KeyBegin(o);
  const bool quoted = text_[at] == '"' || text_[at] == '\'';
  edits_.push_back(
      {at + (quoted ? 1 : 0), at + (quoted ? 1 : 0) + o.key.Scalar().size(), new_name});
  edited_.push_back(&o);
}

std::size_t Upgrader::ValueEnd(const Occurrence& o) const {
  const YAML::Node& v = o.value;
  if (!v.IsDefined() || v.IsNull()) Fail(o, "no value to move to " + NewPath(o));
  const bool block_collection =
      (v.IsMap() || v.IsSequence()) && v.Style() != YAML::EmitterStyle::Flow;
  if (block_collection || v.Mark().line != o.key.Mark().line) {
    Fail(o, "its value is not on the key's line: move it to " + NewPath(o) + " by hand");
  }
  const std::size_t begin = detail::OffsetOf(lines_, v.Mark().line, v.Mark().column);
  const bool in_flow = o.parent.Style() == YAML::EmitterStyle::Flow;
  const std::size_t end = detail::ScanValueEnd(text_, begin, in_flow);
  if (end == std::string::npos || end <= begin) {
    Fail(o, "cannot find where its value ends: move it to " + NewPath(o) + " by hand");
  }
  return end;
}

std::string Upgrader::ValueText(const Occurrence& o) const {
  const std::size_t begin = detail::OffsetOf(lines_, o.value.Mark().line, o.value.Mark().column);
  return text_.substr(begin, ValueEnd(o) - begin);
}

detail::TextEdit Upgrader::Removal(const Occurrence& o) const {
  const std::size_t begin = KeyBegin(o), end = ValueEnd(o);
  const bool in_flow = o.parent.Style() == YAML::EmitterStyle::Flow;
  const std::optional<detail::TextEdit> edit =
      in_flow ? detail::RemoveFlowEntry(text_, begin, end)
              : detail::RemoveBlockEntry(text_, lines_, o.key.Mark().line, begin, end);
  if (!edit) {
    Fail(o,
         "a line edit cannot remove it from its map (it starts a list item or shares its "
         "line): move it to " +
             NewPath(o) + " by hand");
  }
  return *edit;
}

void Upgrader::Move(const std::vector<const Occurrence*>& group,
                    const std::vector<std::string>& chain) {
  const Occurrence& first = *group.front();
  if (const int line = KeyLine(first.parent, chain.front())) {
    Fail(first, "'" + chain.front() + "' is given too (line " + std::to_string(line) +
                    "): move it into that map as " + NewPath(first) + " by hand");
  }
  std::string items;
  for (const Occurrence* o : group) {
    items += (items.empty() ? "" : ", ") + NewSteps(*o->rename).back() + ": " + ValueText(*o);
  }
  std::string entry = "{" + items + "}";
  for (std::size_t i = chain.size(); i-- > 1;) entry = "{" + chain[i] + ": " + entry + "}";
  entry = chain.front() + ": " + entry;
  edits_.push_back({KeyBegin(first), ValueEnd(first), entry});
  edited_.push_back(&first);
  for (std::size_t i = 1; i < group.size(); ++i) {
    edits_.push_back(Removal(*group[i]));
    edited_.push_back(group[i]);
  }
}

std::string Upgrader::Apply() {
  std::vector<std::size_t> order(edits_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return edits_[a].begin < edits_[b].begin; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (edits_[order[k]].begin < edits_[order[k - 1]].end) {
      Fail(*edited_[order[k]], "inside another renamed key's value: rename it by hand");
    }
  }
  std::string out = text_;
  for (std::size_t k = order.size(); k-- > 0;) {
    const detail::TextEdit& e = edits_[order[k]];
    out.replace(e.begin, e.end - e.begin, e.text);
  }
  return out;
}

// ---- The check --------------------------------------------------------------------------------

// A parsed file as a value: scalars with their tag (a quoted "1" is not 1), maps by key.
struct Tree {
  int kind = 0;  // 0 null, 1 scalar, 2 sequence, 3 map
  std::string scalar;
  std::vector<Tree> items;
  std::map<std::string, Tree> keys;
  bool operator==(const Tree& o) const {
    return kind == o.kind && scalar == o.scalar && items == o.items && keys == o.keys;
  }
};

// The tree of `n`; with `renamed`, its old keys moved to their new paths.
Tree Build(const YAML::Node& n, const std::string& path, bool renamed) {
  Tree t;
  if (n.IsScalar()) {
    t.kind = 1;
    t.scalar = n.Tag() + '\n' + n.Scalar();
  } else if (n.IsSequence()) {
    t.kind = 2;
    for (std::size_t i = 0; i < n.size(); ++i) {
      t.items.push_back(Build(n[i], IndexPath(path, int(i)), renamed));
    }
  } else if (n.IsMap()) {
    t.kind = 3;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first);
      const std::string child = ChildPath(path, key);
      const KeyRename* r = renamed ? detail::FindKeyRename(child) : nullptr;
      const std::vector<std::string> steps = r ? NewSteps(*r) : std::vector<std::string>{key};
      Tree* at = &t;
      for (std::size_t i = 0; i < steps.size(); ++i) {
        at = &at->keys[steps[i]];
        if (i + 1 < steps.size()) at->kind = 3;
      }
      *at = Build(kv.second, child, renamed);
    }
  }
  return t;
}

}  // namespace

UpgradedText UpgradeScenarioText(const std::string& yaml, const std::string& source) {
  const YAML::Node root = detail::ParseYamlText(yaml, source);
  std::vector<Occurrence> found;
  Collect(root, "", &found);
  UpgradedText out{yaml, {}};
  if (found.empty()) return out;
  Upgrader upgrader(yaml, source);
  // Moves are grouped by the map they leave and the sub-map they go to, in text order.
  std::map<std::pair<std::string, std::string>, std::vector<const Occurrence*>> moves;
  std::vector<std::pair<std::string, std::string>> move_order;
  for (const Occurrence& o : found) {
    std::vector<std::string> steps = NewSteps(*o.rename);
    out.changes.push_back({o.key.Mark().line + 1, o.key.Mark().column + 1, o.path, NewPath(o)});
    if (steps.size() == 1) {
      upgrader.Rename(o, steps.front());
      continue;
    }
    steps.pop_back();
    const auto group = std::make_pair(o.parent_path, detail::Join(steps, "."));
    if (moves[group].empty()) move_order.push_back(group);
    moves[group].push_back(&o);
  }
  for (const auto& group : move_order) {
    std::vector<std::string> chain = NewSteps(*moves[group].front()->rename);
    chain.pop_back();
    upgrader.Move(moves[group], chain);
  }
  out.text = upgrader.Apply();
  if (!(Build(detail::ParseYamlText(out.text, source), "", false) == Build(root, "", true))) {
    throw std::logic_error(source +
                           ": the upgraded text would not hold the same values under "
                           "the new keys; nothing written (a bug in mmsim upgrade)");
  }
  return out;
}

}  // namespace mm::scenario
