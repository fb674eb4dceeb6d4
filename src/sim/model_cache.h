// Compiled MJCF models, kept per process (internal to mm::sim). Compiling the robot's MJCF is a
// few milliseconds of XML parsing and mesh-free compilation per World; a study's trials that
// differ only in values set on the compiled model (noise, seeds, the foam's stiffness, the
// controller) would pay it for every trial. A World gets its own copy (mj_copyModel), so the
// cache changes nothing in any run: a copy is the compiled model, array for array.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <string>

namespace mm::sim::detail {

/// A new model (the caller frees it with mj_deleteModel) for the MJCF text `xml`, read from
/// `path`: a copy of the one compiled for the same (path, xml) if one of the last few is
/// still held, else compile(), whose result is kept. Thread-safe; compile() runs outside the
/// lock, so two threads may compile the same text once each.
mjModel* CachedModelCopy(const std::string& path, const std::string& xml,
                         const std::function<mjModel*()>& compile);

}  // namespace mm::sim::detail
