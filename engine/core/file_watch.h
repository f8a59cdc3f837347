// Watches a set of files for hot reload. inotify watches their directories, not the files,
// because editors save by writing a temporary file and renaming it over the original (a watch
// on the file's inode would go stale). Without inotify (or on request, for tests) it polls
// mtime + size. The several events one save produces are debounced: poll() hands changes back
// only once no event arrived for `debounceMs`, or for the shorter `settleMs` when every
// pending file's last event finished a write (IN_CLOSE_WRITE, or a rename onto it): a save
// is then complete, and waiting longer only adds latency. No threads; poll() blocks only for
// that settle time, once per save.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace fx {

enum class WatchBackend { automatic, inotify, polling };

struct FileWatchOptions {
  WatchBackend backend = WatchBackend::automatic;
  int debounceMs = 40;  // quiet time after the last event before a change is reported
  int settleMs = 5;     // the same once every pending write has completed (inotify only)
};

class FileWatcher {
 public:
  explicit FileWatcher(FileWatchOptions options = {});
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Replaces the watched set (files that do not exist yet are watched for their creation).
  // Fails only when inotify was required and is unavailable.
  [[nodiscard]] Status watch(const std::vector<std::string>& files);
  // The watched files that changed (normalised, sorted, each once), once the debounce has
  // elapsed; empty otherwise. Blocks only to settle a completed save: at most settleMs.
  [[nodiscard]] std::vector<std::string> poll();

  [[nodiscard]] bool usingInotify() const { return fd_ >= 0; }
  [[nodiscard]] const std::set<std::string>& files() const { return files_; }
  // Absolute and lexically normal: how poll() names files.
  [[nodiscard]] static std::string normalize(const std::string& path);

 private:
  using Clock = std::chrono::steady_clock;
  struct Stamp {
    bool exists = false;
    int64_t mtimeNs = 0, size = 0;
    bool operator!=(const Stamp& o) const {
      return exists != o.exists || mtimeNs != o.mtimeNs || size != o.size;
    }
  };
  [[nodiscard]] static Stamp stamp(const std::string& path);
  void readEvents();
  void pollStamps();
  void touch(const std::string& path, bool complete = false);

  FileWatchOptions options_;
  int fd_ = -1;                          // inotify, non-blocking; -1 when polling
  std::map<int, std::string> dirs_;      // watch descriptor -> directory
  std::set<std::string> files_;          // normalised
  std::map<std::string, Stamp> polled_;  // files checked by stat (all, when polling)
  std::map<std::string, bool> pending_;  // changed, not yet reported -> its write completed
  Clock::time_point lastEvent_;
};

}  // namespace fx
