// Where the module's library code finds models/ and scenarios/. mm::control::DataDir() decides
// by the running program, which here is python3 (/usr/bin), so the module decides by its own
// file instead, with the same rules, and hands the answer over as $MMSIM_DATA_DIR (unless the
// user set it): inside the build tree, the source tree; installed, <prefix>/share/mmsim found
// relative to the module (so a moved prefix works), else the configured install folder.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "bindings.h"

#ifndef MMSIM_SOURCE_DIR
#error "MMSIM_SOURCE_DIR, MMSIM_BUILD_DIR, MMSIM_PYTHON_TO_DATA, MMSIM_INSTALL_DATA_DIR (CMake)"
#endif

namespace mm::python {
namespace {

namespace fs = std::filesystem;

fs::path ModuleFile() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ModuleFile), &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  std::error_code ec;
  fs::path p = fs::weakly_canonical(info.dli_fname, ec);
  return ec ? fs::path(info.dli_fname) : p;
}

bool Inside(const fs::path& path, const fs::path& dir) {
  const fs::path rel = path.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

std::string ModuleDataDir() {
  const fs::path so = ModuleFile();
  if (so.empty()) return MMSIM_INSTALL_DATA_DIR;
  std::error_code ec;
  const fs::path build = fs::weakly_canonical(MMSIM_BUILD_DIR, ec);
  if (!ec && Inside(so, build)) return MMSIM_SOURCE_DIR;
  const fs::path beside = (so.parent_path() / MMSIM_PYTHON_TO_DATA).lexically_normal();
  if (fs::is_directory(beside / "models", ec)) return beside.string();
  return MMSIM_INSTALL_DATA_DIR;
}

}  // namespace

void SetDataDir() {
  const char* env = std::getenv("MMSIM_DATA_DIR");
  if (env == nullptr || *env == '\0') setenv("MMSIM_DATA_DIR", ModuleDataDir().c_str(), 1);
}

}  // namespace mm::python
