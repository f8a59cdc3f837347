// Getting the edited chain onto the GPU: the first load, edits, reloads from disk, saves.
#pragma once

#include "app/viewer_state.h"

namespace fx::viewer {

// Reads the chain file into the model and loads it with its scene (camera s.camera). On failure
// the last good state keeps rendering and s.errors says why.
bool loadFromDisk(ViewerState& s);
// Re-expands and re-prepares the model's chain on the scene already loaded (through a temp file
// written by the chain writer), so every edit runs next frame. Errors as loadFromDisk.
bool applyModel(ViewerState& s);
// Writes the model to s.chainPath.
void saveModel(ViewerState& s);
// Every file the running chain read, plus the chain file itself: what live reload watches.
[[nodiscard]] std::vector<std::string> watchedFiles(ViewerState& s);

}  // namespace fx::viewer
