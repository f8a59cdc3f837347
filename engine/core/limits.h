// Every limit the engine puts on its input, in one place (docs/reliability.md lists them with
// their error ids). Each one is checked before the work it bounds, so a hostile or broken file
// costs an error message instead of a crash, a hang or gigabytes of memory. Readers name these
// constants rather than their own copies; a limit that changes here changes everywhere.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fx::limits {

// Files. Every reader opens only regular files (not directories, FIFOs, devices or sockets)
// and refuses one past its size before reading it.
inline constexpr size_t kPathBytes = 4096;                  // a whole path (PATH_MAX on Linux)
inline constexpr size_t kPathComponentBytes = 255;          // one name between slashes (NAME_MAX)
inline constexpr size_t kTextFileBytes = size_t(64) << 20;  // JSON, GLSL: 64 MiB
inline constexpr size_t kLutFileBytes = size_t(1) << 30;    // a 256^3 .cube is about 0.5 GB
inline constexpr size_t kImageFileBytes = size_t(4) << 30;  // PNG, HDR, PFM

// JSON (engine/core/json_doc.cpp): checked by a scan of the text before any value is built.
inline constexpr int kJsonDepth = 256;                // nested objects and arrays
inline constexpr size_t kJsonBytes = kTextFileBytes;  // one document

// Images, from the sizes their headers claim, before anything is decoded.
inline constexpr int kImageSide = 16384;                 // width or height
inline constexpr size_t kImagePixels = size_t(1) << 26;  // width * height: 1 GiB as RGBA fp32

// Textures the graph allocates (engine/graph): a side of any resource or viewport.
inline constexpr int kTextureSide = 16384;

// GLSL (engine/effect/glsl_source.cpp).
inline constexpr int kGlslIncludeDepth = 32;               // #include files nested in one another
inline constexpr size_t kGlslFileBytes = size_t(1) << 20;  // one GLSL file, checked on disk
// A shader with every #include pasted (a file included twice is pasted twice, so N files that
// each include the next twice would expand to 2^N pastes), checked before each paste.
inline constexpr size_t kGlslExpandedBytes = size_t(4) << 20;

// Effects and chains.
inline constexpr int kLutSizeMin = 2, kLutSizeMax = 256;  // LUT_3D_SIZE of a .cube file
inline constexpr int kRepeat = 256;                       // repeats of one pass
inline constexpr int kIndexExprDepth = 64;                // nesting of an index expression
inline constexpr int kEffectPasses = 256;                 // passes of one effect file
inline constexpr int kChainEntries = 4096;                // effects of one chain
inline constexpr size_t kGraphPasses = size_t(1) << 20;   // passes of one graph file
inline constexpr int kMaskPolygonPoints = 4096;           // points of one mask polygon
// Ear tests one polygon's triangulation may make (engine/core/polygon.cpp); a 4096-point polygon
// of any shape clips within it, so reaching it means the polygon is not simple.
inline constexpr size_t kMaskPolygonWork = size_t(1) << 26;

// glTF (engine/scene/gltf_*.cpp).
inline constexpr size_t kGltfArrayEntries = size_t(1) << 20;   // entries of a top-level array
inline constexpr size_t kGltfAccessorCount = size_t(1) << 24;  // elements of one accessor
inline constexpr size_t kGltfBufferBytes = size_t(1) << 30;    // one buffer, and the whole file
inline constexpr size_t kGltfImagePixels = kImagePixels;       // width * height of one image
// Totals over the whole file, so many references to the same data can't multiply it either,
// and an accessor without a bufferView (all zeros, which the spec allows) can't claim memory
// the file never paid for. Checked on the counts in the JSON before any accessor is read.
inline constexpr size_t kGltfTotalComponents = size_t(1) << 26;   // accessor numbers read
inline constexpr size_t kGltfTotalImagePixels = size_t(1) << 27;  // decoded image pixels
inline constexpr int64_t kGltfIndex = 2147483647;                 // any index field (int32)
// Accessors without a bufferView (zeros) hold at most as many numbers as the file has bytes,
// and at least this many, so a 1 KB file cannot claim gigabytes.
inline constexpr size_t kGltfZeroNumbersMin = size_t(1) << 16;

// The text plan (engine/graph/plan_text.cpp): names listed in one cell before "and N more",
// and the widest a column is padded to.
inline constexpr size_t kPlanTextListed = 16;
inline constexpr size_t kPlanTextColumn = 80;

// Error lists: at most this many are printed; a last line says how many were left out.
inline constexpr size_t kErrorsShown = 100;

}  // namespace fx::limits
