// Shared by the hot-reload tests: poll a HotReloader the way a frame loop does.
#pragma once

#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "engine/gl/hot_reload.h"

namespace fx::test {

// update() until a reload ran; fails the test after `seconds`.
inline gl::HotReloadResult waitReload(gl::HotReloader& hr, int seconds = 3) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < end) {
    gl::HotReloadResult r = hr.update();
    if (r.reloaded) return r;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  FAIL("no reload within " << seconds << " s");
  return {};
}

}  // namespace fx::test
