// The GLSL of a tiled compute pass (chain_tile.h), for the wrapper (glsl_wrap.cpp). Only for
// programs whose tile is active.
#pragma once

#include <string>

#include "engine/effect/program.h"

namespace fx::effect {

// Goes between the declarations and the effect's source: the shared tile, fx_tile_t and its
// fx_fetch / fx_sample overloads, FX_TILED, and the macro that stands fx_tile_in in for the
// tiled sampler.
[[nodiscard]] std::string tilePrelude(const PassProgram& program);

// Goes after the effect's source: the tiled sampler is itself again for main().
[[nodiscard]] std::string tileEpilogue(const PassProgram& program);

// main(): the workgroup loads its tile and apron, waits, then writes its pixels as the untiled
// main() does (ComputeShape: pixelsX per thread, a workgroup width apart).
[[nodiscard]] std::string tiledComputeMain(const PassProgram& program);

// The end of both compute main()s (glsl_wrap.cpp): given `first`, the thread's first pixel in
// the dispatch rectangle, and the constants kGroupX and kPixelsX, it writes the thread's pixels.
extern const char* const kStorePixels;

}  // namespace fx::effect
