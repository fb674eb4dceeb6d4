// Video quality levels (`--quality draft|standard|high`) as renderer settings, and the thread
// counts that let several renders share the cores: llvmpipe (OSMesa) rasterises on
// LP_NUM_THREADS threads of its own per GL context, x264 on as many as ffmpeg picks, so that
// two parallel runs on two cores would otherwise each start two or three threads a core.
//
// Always built (also without OSMesa): the CLI checks --quality before it knows whether videos
// can be made here.
#pragma once

#include <string>
#include <vector>

#include "mm/sim/renderer.h"

namespace mm::sim {

/// The levels (frames/s of each: `sim_render_bench`, docs/running-scenarios.md, Videos):
///   kDraft     640x480, no shadows, no anti-aliasing;
///   kStandard  960x540, no shadows, no anti-aliasing (the default of suite and reproduce);
///   kHigh      1280x720, shadows (2048 texels), 4x multisampling: the look of `mmsim run`.
enum class RenderQuality { kDraft, kStandard, kHigh };

/// "draft", "standard", "high", in that order.
const std::vector<std::string>& RenderQualityNames();
std::string RenderQualityName(RenderQuality quality);

/// Throws std::invalid_argument "quality 'ultra' not known; available: [draft, standard, high]".
RenderQuality ParseRenderQuality(const std::string& name);

/// The renderer settings of a level (its size included; a caller may change the size after).
RendererConfig RendererConfigFor(RenderQuality quality);

/// Worker threads each of `parallel` concurrent renders (or encoders) may use so that together
/// they use `cores` and no more: max(1, cores / parallel). `cores` <= 0 counts as 1.
int ThreadsPerRender(int parallel, int cores);

/// Gives each GL context `threads` threads (ThreadsPerRender): sets LP_NUM_THREADS, llvmpipe's
/// rasteriser threads per context, to `threads`, or to 0 (rasterise in the rendering thread
/// itself) for 1, unless the environment already sets it; returns the value in force. llvmpipe
/// reads it once per process, when the first OSMesa context is made: call this before any
/// Renderer exists and while no other thread runs (setenv is not thread-safe).
std::string UseRendererThreads(int threads);

}  // namespace mm::sim
