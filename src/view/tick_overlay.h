// The overlay collector the videos, the viewer and the state record share lives with the
// record (mm/scenario/output/state_record.h); the viewer's names for it.
#pragma once

#include "mm/scenario/output/state_record.h"

namespace mm::view {

using scenario::CollectTickOverlay;
using scenario::TickOverlay;

}  // namespace mm::view
