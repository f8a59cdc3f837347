// The viewer's panels, one file each (panel_*.cpp). Each draws one ImGui window from the state.
#pragma once

#include <cstdint>

#include "app/viewer_state.h"

namespace fx::viewer {

// The windows' background: an opaque, distinctive blue-grey that the viewer test looks for.
inline constexpr uint8_t kPanelColor[3] = {28, 38, 58};

void applyStyle();
void drawChainPanel(ViewerState& s);
void drawParamsPanel(ViewerState& s);
void drawPlanPanel(ViewerState& s);
void drawTimingPanel(ViewerState& s);
void drawErrorPanel(ViewerState& s);
void drawTimePanel(ViewerState& s);
// Orbit (left drag), pan (right or middle drag), zoom (wheel) where no panel has the mouse.
void handleCameraMouse(ViewerState& s);
// `texture` is a displayable copy of s.inspect (0 when it cannot be shown); `caption` says what
// its colours mean ("" for a colour resource).
void drawTextureView(ViewerState& s, uint32_t texture, int width, int height,
                     const std::string& caption);

}  // namespace fx::viewer
