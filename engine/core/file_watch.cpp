#include "engine/core/file_watch.h"

#include <poll.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

namespace fx {
namespace {

// What a save can look like: in-place write, rename over, delete + create, chmod/touch.
constexpr uint32_t kMask =
    IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_ATTRIB;

std::string parentDir(const std::string& file) {
  return std::filesystem::path(file).parent_path().string();
}

}  // namespace

FileWatcher::FileWatcher(FileWatchOptions options) : options_(options) {
  if (options_.backend != WatchBackend::polling) fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
}

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) close(fd_);
}

std::string FileWatcher::normalize(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  if (ec) p = path;
  return p.lexically_normal().string();
}

FileWatcher::Stamp FileWatcher::stamp(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {true, int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec, int64_t(st.st_size)};
}

Status FileWatcher::watch(const std::vector<std::string>& files) {
  if (options_.backend == WatchBackend::inotify && fd_ < 0)
    return makeError({}, "inotify is unavailable");
  std::set<std::string> next;
  for (const std::string& f : files) next.insert(normalize(f));
  std::map<std::string, Stamp> polled;
  std::set<std::string> dirs;
  for (const std::string& f : next) dirs.insert(parentDir(f));
  if (fd_ >= 0) {
    // Drop the directories no longer needed, then add the new ones.
    for (auto it = dirs_.begin(); it != dirs_.end();) {
      if (!dirs.count(it->second)) {
        inotify_rm_watch(fd_, it->first);
        it = dirs_.erase(it);
      } else {
        ++it;
      }
    }
    for (const std::string& d : dirs) {
      const int wd = inotify_add_watch(fd_, d.c_str(), kMask);
      if (wd >= 0) dirs_[wd] = d;
    }
  }
  for (const std::string& f : next) {
    if (std::any_of(dirs_.begin(), dirs_.end(),
                    [&](const auto& w) { return w.second == parentDir(f); }))
      continue;
    // Polled: a directory inotify could not watch (missing), or no inotify at all. A file
    // already polled keeps its stamp, so a change made during a reload is not lost.
    auto old = polled_.find(f);
    polled[f] = old != polled_.end() ? old->second : stamp(f);
  }
  files_ = std::move(next);
  polled_ = std::move(polled);
  for (auto it = pending_.begin(); it != pending_.end();)
    it = files_.count(it->first) ? std::next(it) : pending_.erase(it);
  return Ok{};
}

void FileWatcher::touch(const std::string& path, bool complete) {
  pending_[path] = complete;
  lastEvent_ = Clock::now();
}

void FileWatcher::readEvents() {
  alignas(inotify_event) char buffer[8192];
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) return;  // EAGAIN: drained
    for (ssize_t at = 0; at < n;) {
      const auto* ev = reinterpret_cast<const inotify_event*>(buffer + at);
      at += ssize_t(sizeof(inotify_event) + ev->len);
      if (ev->mask & IN_Q_OVERFLOW) {
        for (const std::string& f : files_) touch(f);  // lost events: assume everything changed
        continue;
      }
      auto dir = dirs_.find(ev->wd);
      if (dir == dirs_.end()) continue;
      if (ev->mask & IN_IGNORED) {
        // The directory itself went away: poll its files until the next watch().
        for (const std::string& f : files_)
          if (parentDir(f) == dir->second) {
            polled_[f] = stamp(f);
            touch(f);
          }
        dirs_.erase(dir);
        continue;
      }
      if (ev->len == 0) continue;
      const std::string path = dir->second + "/" + ev->name;
      if (files_.count(path)) touch(path, (ev->mask & (IN_CLOSE_WRITE | IN_MOVED_TO)) != 0);
    }
  }
}

void FileWatcher::pollStamps() {
  for (auto& [path, old] : polled_) {
    const Stamp now = stamp(path);
    if (now != old) {
      old = now;
      touch(path);
    }
  }
}

std::vector<std::string> FileWatcher::poll() {
  if (fd_ >= 0) readEvents();
  pollStamps();
  if (pending_.empty()) return {};
  const bool complete =
      std::all_of(pending_.begin(), pending_.end(), [](const auto& p) { return p.second; });
  const int quietMs =
      complete ? std::min(options_.settleMs, options_.debounceMs) : options_.debounceMs;
  const auto left = std::chrono::milliseconds(quietMs) - (Clock::now() - lastEvent_);
  if (left > Clock::duration::zero()) {
    // Events are stamped when read, maybe a frame after the save. A completed save settles
    // here (a few ms at most) rather than a whole frame later, unless more events arrive.
    if (!complete || fd_ < 0) return {};
    pollfd p{fd_, POLLIN, 0};
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(left).count() + 1;
    if (::poll(&p, 1, int(wait)) != 0) return {};  // more events (or an error): next poll()
  }
  std::vector<std::string> changed;
  for (const auto& [path, done] : pending_) changed.push_back(path);
  pending_.clear();
  return changed;
}

}  // namespace fx
