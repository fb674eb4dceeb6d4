// Where mmsim's data (models/, scenarios/, tools/) lives, for the build tree and an install.
#pragma once

#include <string>

namespace mm::control {

/// The folder holding models/ and scenarios/: $MMSIM_DATA_DIR when set and not empty, else the
/// source tree this library was built from.
std::string DataDir();

}  // namespace mm::control
