#include "app/file_poll.h"

namespace fx::viewer {

std::filesystem::file_time_type FilePoll::stamp(const std::string& file) {
  std::error_code ec;
  auto t = std::filesystem::last_write_time(file, ec);
  return ec ? std::filesystem::file_time_type::min() : t;
}

void FilePoll::watch(const std::vector<std::string>& files) {
  times_.clear();
  for (const std::string& f : files) times_[f] = stamp(f);
}

std::vector<std::string> FilePoll::changed() {
  std::vector<std::string> out;
  for (auto& [file, time] : times_) {
    const auto now = stamp(file);
    if (now != time) {
      out.push_back(file);
      time = now;
    }
  }
  return out;
}

}  // namespace fx::viewer
