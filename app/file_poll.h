// The viewer's live reload until engine hot reload (engine/gl/hot_reload.h, HotReloader) is
// wired in: remembers the modification times of the files a chain read and reports changes.
// Polled a few times a second; a deleted file counts as changed when it comes back.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fx::viewer {

class FilePoll {
 public:
  void watch(const std::vector<std::string>& files);
  // The files whose time differs from the last watch() or changed() call.
  [[nodiscard]] std::vector<std::string> changed();

 private:
  [[nodiscard]] static std::filesystem::file_time_type stamp(const std::string& file);
  std::map<std::string, std::filesystem::file_time_type> times_;
};

}  // namespace fx::viewer
