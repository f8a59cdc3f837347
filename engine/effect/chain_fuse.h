// Pointwise fusion (docs/compiler.md, "Pointwise fusion"): a pass that reads the pass before it
// only at its own pixel runs inside that pass's program, so the frame is read and written once
// for the whole run instead of once per pass. Chains are mostly such effects (grade, tint,
// tonemap, negative...), and each unfused one costs a full read and write of the frame.
//
// A follower joins the pass before it when
//   - it is the only pass of an effect whose footprint is 0, run once (pointwise),
//   - it reads that pass's output, which nothing else reads, keeps no history and is a float
//     format of the same size (a fixed-point intermediate is part of an effect's meaning),
//   - it reads that input only through fx_fetch / fx_sample (the fused value stands in for
//     them), has no history input and asks for the same mode,
//   - neither pass belongs to a masked or area entry (their composites need the stored value).
// The head of a run can be any pass: bloom's combine followed by grade, tint and tonemap is one
// pass. A pointwise pass that stays alone says why in PassDesc::fuseNote.
//
// The fused program keeps every member's parameters as uniforms of its own (prefixed
// fx_m<k>_, so two members' `amount` do not collide), in member order: uniform-only reloads
// and the viewer's edits set them by position as for any pass.
#pragma once

#include <functional>

#include "engine/effect/program.h"

namespace fx::effect {

// Whether a program is the only pass of an effect that reads every input at its own pixel.
using PointwiseTest = std::function<bool(const PassProgram&)>;

// Fuses `chain` in place. Runs during expansion, after the last pass exists and before the scene
// pass and linkChain(): it joins passes by the names expansion built with. With `enabled` false
// nothing is fused and each candidate's note says fusion is off.
void fusePointwise(ExpandedChain& chain, const PointwiseTest& pointwise, bool enabled);

// The source of a program that runs `members` one after another at each pixel, each member after
// the first reading the one before it through its sampler `inputs[k]` (unused for k = 0).
[[nodiscard]] PassProgram fusedProgram(const std::vector<const PassProgram*>& members,
                                       const std::vector<std::string>& inputs);

}  // namespace fx::effect
