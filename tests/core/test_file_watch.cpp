// FileWatcher on both backends: in-place writes, temp-file + rename saves, delete + re-create,
// files created after the watch started, debouncing and unwatched neighbours.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "engine/core/file_watch.h"

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("fx_watch_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void saveByRename(const std::string& path, const std::string& text) {
  write(path + ".tmp~", text);
  fs::rename(path + ".tmp~", path);
}

std::vector<std::string> one(const std::string& path) { return {fx::FileWatcher::normalize(path)}; }

// poll() until something changed or `timeoutMs` passed.
std::vector<std::string> waitForChanges(fx::FileWatcher& watcher, int timeoutMs) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  for (;;) {
    std::vector<std::string> changed = watcher.poll();
    if (!changed.empty() || std::chrono::steady_clock::now() >= end) return changed;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

constexpr int kTimeoutMs = 2000;

}  // namespace

TEST_CASE("file watch on both backends") {
  for (fx::WatchBackend backend : {fx::WatchBackend::inotify, fx::WatchBackend::polling}) {
    CAPTURE(int(backend));
    TempDir dir;
    const std::string a = dir.file("a.glsl"), b = dir.file("b.json"), other = dir.file("x.txt");
    write(a, "one");
    write(b, "{}");
    fx::FileWatcher watcher({backend, 20, 20});
    REQUIRE(watcher.watch({a, b}).ok());
    CHECK(watcher.usingInotify() == (backend == fx::WatchBackend::inotify));
    CHECK(watcher.poll().empty());

    SUBCASE("an in-place write is seen once, after the debounce") {
      write(a, "two!");
      // Polling cannot tell a completed save, so it waits out the debounce (inotify settles).
      if (backend == fx::WatchBackend::polling) CHECK(watcher.poll().empty());
      CHECK(waitForChanges(watcher, kTimeoutMs) == one(a));
      CHECK(watcher.poll().empty());
    }
    SUBCASE("a save by temp file and rename is seen") {
      saveByRename(b, "{\"x\": 1}");
      CHECK(waitForChanges(watcher, kTimeoutMs) == one(b));
    }
    SUBCASE("delete then re-create is seen, both times") {
      fs::remove(a);
      CHECK(waitForChanges(watcher, kTimeoutMs) == one(a));
      write(a, "back again");
      CHECK(waitForChanges(watcher, kTimeoutMs) == one(a));
    }
    SUBCASE("several writes in a burst report once") {
      for (int k = 0; k < 5; ++k) write(a, std::string(size_t(k + 5), 'x'));
      write(b, "{ }");
      auto changed = waitForChanges(watcher, kTimeoutMs);
      CHECK(changed.size() == 2);
      CHECK(waitForChanges(watcher, 60).empty());
    }
    SUBCASE("an unwatched neighbour is ignored") {
      write(other, "noise");
      CHECK(waitForChanges(watcher, 100).empty());
    }
    SUBCASE("a file that does not exist yet is seen when created") {
      const std::string later = dir.file("later.glsl");
      REQUIRE(watcher.watch({a, b, later}).ok());
      write(later, "hello");
      CHECK(waitForChanges(watcher, kTimeoutMs) == one(later));
    }
    SUBCASE("a file dropped from the set is no longer reported") {
      REQUIRE(watcher.watch({b}).ok());
      write(a, "changed, unwatched");
      CHECK(waitForChanges(watcher, 100).empty());
    }
  }
}

TEST_CASE("file watch: a missing directory is polled until it appears") {
  TempDir dir;
  const std::string f = dir.file("sub/late.glsl");
  fx::FileWatcher watcher({fx::WatchBackend::automatic, 20});
  REQUIRE(watcher.watch({f}).ok());
  fs::create_directories(dir.path / "sub");
  write(f, "made");
  CHECK(waitForChanges(watcher, kTimeoutMs) == one(f));
}

TEST_CASE("file watch: a completed write settles early, one still open waits for the debounce") {
  TempDir dir;
  const std::string f = dir.file("a.glsl");
  write(f, "one");
  fx::FileWatcher watcher({fx::WatchBackend::inotify, 1000, 5});
  REQUIRE(watcher.watch({f}).ok());
  const auto start = std::chrono::steady_clock::now();
  write(f, "two");  // closed: IN_CLOSE_WRITE
  CHECK(waitForChanges(watcher, kTimeoutMs) == one(f));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::milliseconds(500));

  std::ofstream open(f, std::ios::binary);
  open << "half" << std::flush;  // modified, not closed: a save in progress
  CHECK(waitForChanges(watcher, 200).empty());
  open << " and the rest";
  open.close();
  CHECK(waitForChanges(watcher, kTimeoutMs) == one(f));
}
