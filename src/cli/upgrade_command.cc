// mmsim upgrade FILE...: rewrites scenario files written for an older release to today's key
// names (mm/scenario/upgrade.h), each in place through a temporary file and a rename, so that a
// file is either the old text or the whole new one. --check writes nothing.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/schema/upgrade.h"

namespace mm::cli {
namespace {

namespace fs = std::filesystem;

// The file's text; a ScenarioError naming it when it cannot be read.
std::string ReadText(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw scenario::ScenarioError(path + ": expected a scenario file, found " +
                                      (fs::exists(path, ec) ? "no regular file" : "nothing"),
                                  path, 0, 0, "");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    throw scenario::ScenarioError(path + ": cannot read the file", path, 0, 0, "");
  }
  return text.str();
}

// Replaces the file (the target of a symbolic link) by `text` with one rename, keeping its
// permissions.
void WriteInPlace(const std::string& path, const std::string& text) {
  std::error_code ec;
  const fs::path target = fs::is_symlink(path, ec) ? fs::canonical(path) : fs::path(path);
  const fs::path temp = target.string() + ".upgrade-" + std::to_string(::getpid()) + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      throw std::runtime_error("upgrade: cannot write " + temp.string());
    }
  }
  fs::permissions(temp, fs::status(target).permissions(), ec);
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw std::runtime_error("upgrade: cannot replace " + target.string() + ": " + ec.message());
  }
}

// Upgrades one file; the number of keys it changes (or would change, with `check`).
std::size_t UpgradeFile(const std::string& path, bool check) {
  const std::string text = ReadText(path);
  const scenario::UpgradedText up = scenario::UpgradeScenarioText(text, path);
  for (const scenario::KeyUpgrade& c : up.changes) {
    std::printf("%s:%d:%d: %s -> %s\n", path.c_str(), c.line, c.column, c.old_path.c_str(),
                c.new_path.c_str());
  }
  if (!check && !up.changes.empty()) WriteInPlace(path, up.text);
  return up.changes.size();
}

int RunUpgrade(const std::vector<std::string>& files, bool check) {
  std::size_t keys = 0, changed = 0, bad = 0;
  for (const std::string& path : files) {
    try {
      const std::size_t n = UpgradeFile(path, check);
      keys += n;
      changed += n > 0;
    } catch (const scenario::ScenarioError& e) {  // this file is bad; the others still go
      std::fprintf(stderr, "%s\n", e.what());
      ++bad;
    }
  }
  std::printf(
      "%zu %s in %zu of %zu %s %s%s\n", keys, keys == 1 ? "key" : "keys", changed, files.size(),
      files.size() == 1 ? "file" : "files", check ? "to upgrade" : "upgraded",
      bad ? (", " + std::to_string(bad) + " not readable as YAML or not upgradable").c_str() : "");
  if (bad) return kExitUsage;
  return check && keys > 0 ? kExitRunFailed : kExitOk;
}

}  // namespace

Subcommand RegisterUpgradeCommand(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto check = std::make_shared<bool>(false);
  CLI::App* upgrade = app.add_subcommand(
      "upgrade",
      "Rewrite scenario files in place from renamed keys to today's names, keeping comments "
      "and layout; prints FILE:LINE:COL: OLD -> NEW per key");
  upgrade->add_option("files", *files, "Scenario files")->required();
  upgrade->add_flag("--check", *check,
                    "Write nothing: print what would change; exit 1 if anything would");
  upgrade->footer(
      "Exit codes: 0 done (or up to date), 1 --check found keys to upgrade (or a "
      "file could not be written), 2 a file is not YAML or has a key that cannot be "
      "rewritten exactly (FILE:LINE:COL: key: why).");
  return {upgrade, [files, check] { return RunUpgrade(*files, *check); }};
}

}  // namespace mm::cli
