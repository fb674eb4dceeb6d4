// Where mmsim's data (models/, scenarios/, tools/) lives, for the build tree and an install.
#pragma once

#include <string>

namespace mm::control {

/// What DataDir() chooses from; each path absolute, or empty when unknown.
struct DataDirSources {
  std::string env;          ///< $MMSIM_DATA_DIR
  std::string executable;   ///< the running program (/proc/self/exe)
  std::string build_dir;    ///< the build tree this library was built in
  std::string source_dir;   ///< the source tree it was built from
  std::string install_dir;  ///< <install prefix>/share/mmsim, as configured
};

/// The folder holding models/, scenarios/ and tools/, the first that applies of:
///  1. $MMSIM_DATA_DIR, when set and not empty;
///  2. <folder of the running program>/../share/mmsim, when it holds models/: an installed mmsim,
///     also after its prefix was moved or unpacked elsewhere;
///  3. the source tree, when the running program lies inside the build tree (build/mmsim, the
///     tests and benchmarks): a developer's build uses its own sources, even beside an install;
///  4. <install prefix>/share/mmsim as configured (CMAKE_INSTALL_PREFIX), even when it does not
///     exist, so that a program outside the build tree (one linking an installed mm::control)
///     never reads the build tree's data, and a missing file names where it was expected.
/// A program linking an install that was moved from its prefix sets $MMSIM_DATA_DIR (CMake's
/// find_package(mmsim) gives the folder as mmsim_DATA_DIR).
std::string DataDir();

/// The rule of DataDir() over given sources (DataDir() passes the real ones); for the tests.
std::string ResolveDataDir(const DataDirSources& sources);

}  // namespace mm::control
