#include "mm/control/data_dir.h"

#include <cstdlib>

namespace mm::control {

std::string DataDir() {
  const char* env = std::getenv("MMSIM_DATA_DIR");
  if (env != nullptr && *env != '\0') return env;
  return MMSIM_SOURCE_DIR;
}

}  // namespace mm::control
