// Chain -> graph. Each enabled entry becomes an effect instance ("bloom", then "bloom#2"), each
// pass (and each iteration of a repeated pass) a graph pass "INSTANCE/PASS[i]" writing the
// resource "INSTANCE/OUTPUT[i]". The first effect reads scene.color; each next one reads its
// predecessor's result; the last pass writes the imported `output`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/effect/chain.h"
#include "engine/effect/library.h"
#include "engine/effect/program.h"

namespace fx::effect {

struct ExpandOptions {
  // Add a `scene` pass writing scene.color, plus scene.depth/velocity/normal where a pass reads
  // them (the GL scene renderer runs it).
  bool scenePass = false;
  // Promote every 16-bit float intermediate to 32-bit (rgba16f -> rgba32f, ...): accuracy tests
  // and `--precision fp32`. 8-bit formats are kept: they are part of an effect's meaning.
  bool fp32 = false;
  // --mode: compute or fragment for every pass that can (a composite stays fragment, an
  // unstorable format too); auto_ keeps each effect's own choice.
  PassMode mode = PassMode::auto_;
  // Fuse runs of pointwise passes into one program (chain_fuse.h); --no-fuse turns it off, as
  // does the chain's "fuse": false.
  bool fuse = true;
  // --compute-shape: how every compute pass maps threads to pixels. Unset: kDefaultComputeShape,
  // and the tile table's shape for tiled passes (chain_tile.h).
  std::optional<ComputeShape> shape;
  // Run passes that declare a tile from shared memory (chain_tile.h); --no-tile turns it off.
  bool tile = true;
  // Make the outputs that passes declare as mip levels or array layers ("level") the levels or
  // layers of one texture (chain_levels.h); off, each stays a texture of its own, which renders
  // the same pixels (--no-levels, to compare the two).
  bool levels = true;
  // The scene's mask names, for entries with "mask" (chain_mask.h); empty: the input has none.
  std::vector<std::string> masks;
};

// `chain` must have been through resolveChain().
[[nodiscard]] Result<ExpandedChain> expandChain(const Chain& chain, EffectLibrary& library,
                                                const ExpandOptions& options = {});

}  // namespace fx::effect
