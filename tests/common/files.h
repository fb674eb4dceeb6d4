// File helpers shared by the test programs: read a whole file, and name a scratch folder.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mm::test {

/// The whole file as bytes; empty when it cannot be read (the caller's EXPECT says why).
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// <tmp>/<prefix><name>_<pid>, removed if a previous run left it (not created: the code under
/// test creates its output folder, and some tests check that it does). The pid keeps two test
/// runs at once (two build trees, two users) out of each other's folders.
inline std::filesystem::path CleanTempPath(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

/// The lines of `text` without their '\n'; a last line without one is kept (a torn row counts).
inline std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string::size_type start = 0;
  for (auto nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', start)) {
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

/// Every scenario file under `root` (recursively, sorted): the *.yaml files except the
/// reproduce plans (reproduce.yaml, which says what `mmsim reproduce` runs, is not a scenario)
/// and the study files of a studies/ folder (StudyFilesUnder).
inline std::vector<std::filesystem::path> ScenarioFilesUnder(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() == ".yaml" && e.path().filename() != "reproduce.yaml" &&
        e.path().parent_path().filename() != "studies") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The study files (mm/scenario/study.h) under `root`: the *.yaml of its studies/ folders.
inline std::vector<std::filesystem::path> StudyFilesUnder(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() == ".yaml" && e.path().parent_path().filename() == "studies") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace mm::test
