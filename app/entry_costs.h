// What each chain entry costs, for the Timing panel: the GPU time of its passes (rolling
// averages from TimingHistory) beside the values of its quality settings (parameters marked
// "quality" in effect.json), so a user who changes a setting sees what it buys. Window-free,
// so tests/viewer checks it.
#pragma once

#include <string>
#include <vector>

#include "app/chain_model.h"
#include "app/timing_history.h"
#include "engine/effect/program.h"
#include "engine/gl/executor.h"

namespace fx::viewer {

// One row: the passes of one entry, or one pass that several entries share (fused pointwise
// effects run as one program, so only their sum is measured), or the scene or mask pass.
struct EntryCost {
  std::vector<std::string> instances;  // chain instance names; empty for the scene and mask passes
  std::string label;                   // "bloom", "grade + tint + tonemap (fused)", "scene"
  std::string quality;                 // "quality fast, levels 5"; "" when there are none
  double ms = 0.0;
  int passes = 0;
};

// The rows in the order their first pass runs.
[[nodiscard]] std::vector<EntryCost> entryCosts(ChainModel& model,
                                                const effect::ExpandedChain& chain,
                                                const gl::Executor& executor,
                                                const TimingHistory& timing);

// "quality medium, samples 8": the quality settings of entry `index` with their values.
[[nodiscard]] std::string qualitySummary(ChainModel& model, int index);

}  // namespace fx::viewer
