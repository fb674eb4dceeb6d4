#include "mm/control/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

// CMake gives these to this file only: the installed library must not hand a build tree's path
// to the programs linking it (see DataDir()).
#ifndef MMSIM_SOURCE_DIR
#error "MMSIM_SOURCE_DIR must be defined (CMakeLists.txt)"
#endif
#ifndef MMSIM_BUILD_DIR
#error "MMSIM_BUILD_DIR must be defined (CMakeLists.txt)"
#endif
#ifndef MMSIM_INSTALL_DATA_DIR
#error "MMSIM_INSTALL_DATA_DIR must be defined (CMakeLists.txt)"
#endif

namespace mm::control {
namespace {

namespace fs = std::filesystem;

// The path with symbolic links resolved where it exists, so that two spellings compare equal.
fs::path Canonical(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  return ec ? fs::path(path).lexically_normal() : p;
}

// True when `path` is `dir` or lies below it (whole components: /a/build2 is not in /a/build).
bool IsInside(const fs::path& path, const fs::path& dir) {
  auto d = dir.begin(), p = path.begin();
  for (; d != dir.end(); ++d, ++p) {
    if (d->empty()) continue;  // the empty last element of a path ending in '/'
    if (p == path.end() || *p != *d) return false;
  }
  return true;
}

bool HoldsModels(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "models", ec);
}

std::string ExecutablePath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

}  // namespace

std::string ResolveDataDir(const DataDirSources& sources) {
  if (!sources.env.empty()) return sources.env;
  if (!sources.executable.empty()) {
    const fs::path exe = Canonical(sources.executable);
    const fs::path beside = (exe.parent_path() / ".." / "share" / "mmsim").lexically_normal();
    if (HoldsModels(beside)) return beside.string();
    if (!sources.build_dir.empty() && IsInside(exe, Canonical(sources.build_dir))) {
      return sources.source_dir;
    }
  }
  return sources.install_dir;
}

std::string DataDir() {
  DataDirSources sources;
  if (const char* env = std::getenv("MMSIM_DATA_DIR"); env != nullptr) sources.env = env;
  sources.executable = ExecutablePath();
  sources.build_dir = MMSIM_BUILD_DIR;
  sources.source_dir = MMSIM_SOURCE_DIR;
  sources.install_dir = MMSIM_INSTALL_DATA_DIR;
  return ResolveDataDir(sources);
}

}  // namespace mm::control
