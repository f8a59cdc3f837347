// A chain file, rendered: load -> expand -> compile -> prepare, then frames. Used by the CLI's
// render and bench commands and by the tests; a failed (re)load keeps the last good state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image.h"
#include "engine/effect/program.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"

namespace fx::gl {

struct RenderSettings {
  int width = 0, height = 0;  // 0: the input image's size
  std::string input;          // image file; "" uses the chain's "input"
  Image inputImage;           // used instead of any file when it has pixels (benchmarks: noise)
  effect::PassMode mode = effect::PassMode::auto_;
  bool fp32 = false;                    // promote 16-bit float intermediates to 32-bit
  std::vector<std::string> searchPath;  // empty: effect::defaultEffectPath()
  bool timers = true;
  bool copyOnly = false;  // ignore the chain: one compute copy of the input (bench baseline)
};

class ChainRenderer {
 public:
  // Errors carry file:line:col; warnings (clamped parameters) are in warnings().
  [[nodiscard]] Status load(const std::string& chainPath, const RenderSettings& settings);

  void renderFrame(double time, double deltaTime);

  [[nodiscard]] int width() const { return plan_.width; }
  [[nodiscard]] int height() const { return plan_.height; }
  [[nodiscard]] const graph::Plan& plan() const { return plan_; }
  [[nodiscard]] const effect::ExpandedChain& chain() const { return chain_; }
  [[nodiscard]] const std::vector<effect::Warning>& warnings() const { return chain_.warnings; }
  [[nodiscard]] Executor& executor() { return executor_; }

 private:
  Executor executor_;
  effect::ExpandedChain chain_;
  graph::Plan plan_;
  FrameInputs frame_;
};

}  // namespace fx::gl
