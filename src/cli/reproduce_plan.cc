#include "reproduce_plan.h"

#include <fnmatch.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "exit_codes.h"
#include "sweep_grid.h"

namespace mm::cli {

namespace {

const std::vector<std::string> kTopKeys = {"runs"};
const std::vector<std::string> kEntryKeys = {"files", "group", "seeds",          "out",
                                             "video", "grid",  "fault_free_twin"};
const std::vector<std::string> kEntryRequired = {"files", "group", "seeds", "out"};
const std::vector<std::string> kGroups = {"table", "figure", "faults", "robots"};
const std::vector<std::string> kBools = {"true", "false"};
const std::vector<std::string> kSeeds = {"command_line", "scenario"};
const std::vector<std::string> kVideos = {"all", "first_seed", "none"};
constexpr const char* kSeedField = "{seed}";

// Edit distance, for "did you mean".
std::size_t Distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string Joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// What a node holds, for "found ...".
std::string Found(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return node.size() == 0 ? "an empty list" : "a list";
  return node.size() == 0 ? "an empty map" : "a map";
}

// A key of a map with where it is written, and its value.
struct Field {
  std::string key;
  YAML::Mark mark;  // of the value (of the key when the value is missing)
  YAML::Node value;
  int key_line = 0;  // 1-based
};

class PlanReader {
 public:
  explicit PlanReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& key,
                         const std::string& message) const {
    std::string where = path_;
    if (mark.line >= 0) {
      where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    }
    throw UsageError(where + ": " + (key.empty() ? "" : key + ": ") + message);
  }

  // The fields of the map `node` (the value of `key`, written at `mark`): each key one of
  // `allowed`, given once; every one of `required` present.
  std::vector<Field> Fields(const YAML::Node& node, const std::string& key, const YAML::Mark& mark,
                            const std::vector<std::string>& allowed,
                            const std::vector<std::string>& required) const {
    if (!node.IsMap()) {
      Fail(mark, key, "expected a map of [" + Joined(allowed) + "], found " + Found(node));
    }
    std::vector<Field> fields;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Mark key_mark = it->first.Mark();
      if (!it->first.IsScalar()) {
        Fail(key_mark, key, "expected a key name, found " + Found(it->first));
      }
      const std::string name = it->first.Scalar();
      const std::string path = key.empty() ? name : key + "." + name;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        Fail(key_mark, path, UnknownKey(name, key, allowed));
      }
      for (const Field& f : fields) {
        if (f.key == name) {
          Fail(key_mark, path, "given twice (also at line " + std::to_string(f.key_line) + ")");
        }
      }
      const YAML::Mark value_mark = it->second.Mark();
      const bool at_value = value_mark.line >= 0 && !it->second.IsNull();  // `key:` alone
      fields.push_back({name, at_value ? value_mark : key_mark, it->second, key_mark.line + 1});
    }
    for (const std::string& r : required) {
      const bool present =
          std::any_of(fields.begin(), fields.end(), [&](const Field& f) { return f.key == r; });
      if (!present) Fail(mark, key, "missing key '" + r + "' [keys: " + Joined(allowed) + "]");
    }
    return fields;
  }

  // A non-empty single value.
  std::string Text(const Field& f, const std::string& path) const {
    if (!f.value.IsScalar() || f.value.Scalar().empty()) {
      Fail(f.mark, path, "expected a value, found " + Found(f.value));
    }
    return f.value.Scalar();
  }

  std::string Choice(const Field& f, const std::string& path,
                     const std::vector<std::string>& choices) const {
    const std::string text = f.value.IsScalar() ? f.value.Scalar() : "";
    if (std::find(choices.begin(), choices.end(), text) == choices.end()) {
      Fail(f.mark, path, "expected one of [" + Joined(choices) + "], found " + Found(f.value));
    }
    return text;
  }

  // A value or a list of values, at least one.
  std::vector<std::string> Texts(const Field& f, const std::string& path) const {
    if (!f.value.IsSequence()) return {Text(f, path)};
    if (f.value.size() == 0) Fail(f.mark, path, "expected at least one value, found an empty list");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < f.value.size(); ++i) {
      const Field item{"", f.value[i].Mark(), f.value[i]};
      out.push_back(Text(item, path + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  std::vector<std::string> Grid(const Field& f, const std::string& path) const;
  PlanEntry Entry(const YAML::Node& node, const YAML::Mark& mark, const std::string& path) const;
  void CheckEntry(const PlanEntry& e, const Field& out, const Field* video,
                  const std::string& path) const;
  ReproducePlan Plan(const YAML::Node& root) const;

 private:
  static std::string UnknownKey(const std::string& name, const std::string& in,
                                const std::vector<std::string>& allowed) {
    std::string message =
        "unknown key '" + name + "' " + (in.empty() ? "at the top level" : "in " + in);
    const std::string* closest = nullptr;
    std::size_t best = 3;  // suggest a key at most two edits away
    for (const std::string& a : allowed) {
      const std::size_t d = Distance(name, a);
      if (d < best) {
        best = d;
        closest = &a;
      }
    }
    if (closest != nullptr) message += "; did you mean '" + *closest + "'?";
    return message + " [valid: " + Joined(allowed) + "]";
  }

  std::string path_;
};

// Each parameter checked alone (so that a mistake names its item), then the grid's size.
std::vector<std::string> PlanReader::Grid(const Field& f, const std::string& path) const {
  auto message = [](const std::invalid_argument& e) {
    std::string what = e.what();  // SweepGrid names the parameter as sweep's --param
    if (what.rfind("--param: ", 0) == 0) return what.substr(9);
    if (what.rfind("--param ", 0) == 0) return what.substr(8);
    return what;
  };
  const std::vector<std::string> grid = Texts(f, path);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    try {
      SweepGrid({grid[i]});
    } catch (const std::invalid_argument& e) {
      if (!f.value.IsSequence()) Fail(f.mark, path, message(e));
      Fail(f.value[i].Mark(), path + "[" + std::to_string(i) + "]", message(e));
    }
  }
  try {
    SweepGrid(grid);
  } catch (const std::invalid_argument& e) {
    Fail(f.mark, path, message(e));
  }
  return grid;
}

PlanEntry PlanReader::Entry(const YAML::Node& node, const YAML::Mark& mark,
                            const std::string& path) const {
  PlanEntry e;
  const std::vector<Field> fields = Fields(node, path, mark, kEntryKeys, kEntryRequired);
  const Field* out = nullptr;
  const Field* video = nullptr;
  for (const Field& f : fields) {
    const std::string key = path + "." + f.key;
    if (f.key == "files") e.files = Texts(f, key);
    if (f.key == "group") e.group = Choice(f, key, kGroups);
    if (f.key == "seeds") {
      e.seeds =
          Choice(f, key, kSeeds) == "command_line" ? PlanSeeds::kCommandLine : PlanSeeds::kScenario;
    }
    if (f.key == "out") {
      e.out = Text(f, key);
      out = &f;
    }
    if (f.key == "video") {
      video = &f;
      const std::string v = Choice(f, key, kVideos);
      e.video = v == "all"    ? PlanVideo::kAll
                : v == "none" ? PlanVideo::kNone
                              : PlanVideo::kFirstSeed;
    }
    if (f.key == "grid") e.grid = Grid(f, key);
    if (f.key == "fault_free_twin") e.fault_free_twin = Choice(f, key, kBools) == "true";
  }
  CheckEntry(e, *out, video, path);  // `out` is required: Fields checked it is there
  return e;
}

// What the keys mean together: each seed's runs need their own folder, a folder below OUT.
void PlanReader::CheckEntry(const PlanEntry& e, const Field& out, const Field* video,
                            const std::string& path) const {
  const bool per_seed = e.seeds == PlanSeeds::kCommandLine;
  const bool has_field = e.out.find(kSeedField) != std::string::npos;
  if (per_seed && !has_field) {
    Fail(out.mark, path + ".out",
         "expected a folder with {seed} in it for seeds: command_line (each seed's runs go to "
         "their own folder), found '" +
             e.out + "'");
  }
  if (!per_seed && has_field) {
    Fail(out.mark, path + ".out", "{seed} needs seeds: command_line, found '" + e.out + "'");
  }
  if (!per_seed && e.video == PlanVideo::kFirstSeed) {
    Fail(video->mark, path + ".video", "first_seed needs seeds: command_line");
  }
  std::istringstream parts(e.out);
  for (std::string part; std::getline(parts, part, '/');) {
    if (part.empty() || part == "." || part == ".." || e.out.front() == '/') {
      Fail(out.mark, path + ".out",
           "expected a relative folder below OUT (no empty, '.' or '..' parts), found '" + e.out +
               "'");
    }
  }
}

ReproducePlan PlanReader::Plan(const YAML::Node& root) const {
  ReproducePlan plan;
  plan.path = path_;
  for (const Field& f : Fields(root, "", root.Mark(), kTopKeys, kTopKeys)) {
    if (!f.value.IsSequence() || f.value.size() == 0) {
      Fail(f.mark, "runs", "expected a list of entries, found " + Found(f.value));
    }
    for (std::size_t i = 0; i < f.value.size(); ++i) {
      plan.entries.push_back(
          Entry(f.value[i], f.value[i].Mark(), "runs[" + std::to_string(i) + "]"));
    }
  }
  return plan;
}

}  // namespace

const PlanEntry* ReproducePlan::Match(const std::string& rel_path) const {
  for (const PlanEntry& entry : entries) {
    for (const std::string& pattern : entry.files) {
      if (::fnmatch(pattern.c_str(), rel_path.c_str(), 0) == 0) return &entry;
    }
  }
  return nullptr;
}

std::string PlanOutFolder(const PlanEntry& entry, unsigned long long seed) {
  std::string out = entry.out;
  const std::string field = kSeedField;
  for (auto pos = out.find(field); pos != std::string::npos; pos = out.find(field, pos)) {
    out.replace(pos, field.size(), std::to_string(seed));
  }
  return out;
}

ReproducePlan LoadReproducePlan(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw UsageError(path +
                     ": cannot open the reproduce plan (a scenarios folder for reproduce "
                     "needs a reproduce.yaml; see scenarios/paper/reproduce.yaml)");
  }
  std::stringstream text;
  text << in.rdbuf();
  const PlanReader reader(path);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text.str());
  } catch (const YAML::Exception& e) {  // a syntax error, an unknown alias, ...
    reader.Fail(e.mark, "", "YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    reader.Fail(documents[1].Mark(), "",
                "expected one YAML document, found " + std::to_string(documents.size()) +
                    " (a '---' line)");
  }
  return reader.Plan(documents.empty() ? YAML::Node() : documents[0]);
}

}  // namespace mm::cli
