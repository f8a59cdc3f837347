// Everything the panels read and change, in one plain struct: the panels are functions of it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/chain_model.h"
#include "app/orbit_camera.h"
#include "app/timing_history.h"
#include "engine/gl/hot_reload.h"
#include "engine/gl/scene/scene_chain_renderer.h"

namespace fx::viewer {

struct ViewerState {
  explicit ViewerState(std::vector<std::string> searchPath) : model(std::move(searchPath)) {}

  ChainModel model;
  gl::SceneChainRenderer renderer;
  gl::SceneRenderSettings settings;
  std::string chainPath;  // where Save writes

  // Load and compile errors (file:line:col) are the reloader's, kept until a reload succeeds;
  // set while the viewer runs. `errors` holds the viewer's own (saving, screenshots, edits).
  const gl::HotReloader* reloader = nullptr;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  std::string status;  // one line: "saved ...", "reloaded ..."

  double time = 0.0, speed = 1.0;
  bool playing = true;
  TimingHistory timing;

  int selected = 0;                  // chain entry whose parameters are shown
  std::string inspect;               // plan resource shown in the texture view; "" none
  int camera = -1;                   // glTF camera index; -1 the file's first / the default
  std::optional<OrbitCamera> orbit;  // set once the mouse moves the camera; reset drops it
  bool showUi = true;
  bool reloadRequested = false;       // F5: re-read the chain file from disk
  bool sceneReloadRequested = false;  // another camera: the scene renderer again
  bool saveRequested = false;
  std::string screenshotRequest;  // a PNG path, written after this frame's UI
};

}  // namespace fx::viewer
