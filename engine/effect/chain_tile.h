// Shared-memory tiling (docs/compiler.md, "Shared-memory tiling"): a compute pass that reads a
// neighbourhood of one input (a blur's taps) re-reads each texel many times from the texture.
// A pass that declares a tile instead has each workgroup load the pixels it writes, plus an apron
// of the radius around them, into shared memory once; fx_fetch on that input then reads shared
// memory. The effect's GLSL is unchanged: the wrapper (glsl_tile.cpp) generates the load and
// stands a value of type fx_tile_t in for the sampler.
//
// Reads outside the loaded tile (a footprint declared too small, a radius past the parameter's
// max) fall back to the texture, so tiling changes speed, never the result.
//
// A tiled pass runs untiled, and its plan note says why, when tiling is off (--no-tile), it runs
// as a fragment pass, its radius has no upper bound, its input is a history or texture, the
// input is read other than through fx_fetch / fx_sample (or helpers with an fx_tile_t
// overload), the input is not the size of the output, or the apron does not fit the shared
// memory GL guarantees.
#pragma once

#include <string>

#include "engine/effect/chain.h"
#include "engine/effect/program.h"

namespace fx::effect {

// GL 4.5's guaranteed MAX_COMPUTE_SHARED_MEMORY_SIZE. Plans are device-independent, so a tile
// is sized against it rather than against the card's larger limit.
inline constexpr int kTileSharedBytes = 32768;

// The tile of a pass instance; adds the uniform holding its radius now to `prog.uniforms`.
// `prog.source` must be set: a sampler used other than through fx_fetch is found here, before
// fusion renames it.
void addProgramTile(const EffectDesc& effect, const ChainEntry& entry, const PassTile& tile,
                    PassProgram& prog);

// Which tiled programs run tiled: after linkChain() and annotateModes(), and again whenever the
// modes change. Sets the tiled shape from the tile table unless --compute-shape chose one, and
// says in PassDesc::tileNote what was decided.
void annotateTiles(ExpandedChain& chain);

// The workgroup shape the table gives a tiled pass along these axes.
[[nodiscard]] ComputeShape tileShape(bool alongX, bool alongY);

// Bytes of shared memory the tile of `tile` takes with workgroups of `shape`.
[[nodiscard]] int tileSharedBytes(const ProgramTile& tile, const ComputeShape& shape);

}  // namespace fx::effect
