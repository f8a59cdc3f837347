#include "engine/core/file_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "engine/core/error_ids.h"
#include "engine/core/limits.h"

namespace fx {
namespace {

// Closes the descriptor on every return path.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

Error at(ErrorId id, const std::string& path, std::string message) {
  return makeError(id, SourceLoc{path}, std::move(message));
}

}  // namespace

Status checkPathLimits(const std::string& path) {
  if (path.size() > limits::kPathBytes)
    return at(ErrorId::path_too_long, path.substr(0, 64) + "...",
              "path is " + std::to_string(path.size()) + " bytes, above the limit of " +
                  std::to_string(limits::kPathBytes));
  size_t start = 0;
  while (start <= path.size()) {
    size_t slash = path.find('/', start);
    if (slash == std::string::npos) slash = path.size();
    if (slash - start > limits::kPathComponentBytes)
      return at(ErrorId::path_component_too_long, path,
                "a name in the path is " + std::to_string(slash - start) +
                    " bytes, above the limit of " + std::to_string(limits::kPathComponentBytes));
    start = slash + 1;
  }
  return Ok{};
}

Result<std::string> readRegularFile(const std::string& path, size_t maxBytes, const char* what) {
  if (Status s = checkPathLimits(path); !s) return s.errors();
  Fd f;
  // O_NONBLOCK: opening a FIFO without a writer must not wait for one. It changes nothing for
  // the regular files that are read below.
  f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (f.fd < 0)
    return at(ErrorId::file_unreadable, path,
              std::string("cannot open ") + what + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    return at(ErrorId::file_unreadable, path,
              std::string("cannot read ") + what + ": " + std::strerror(errno));
  if (S_ISDIR(st.st_mode))
    return at(ErrorId::file_unreadable, path,
              std::string("cannot read ") + what + ": it is a directory");
  if (!S_ISREG(st.st_mode))
    return at(ErrorId::file_not_regular, path,
              std::string("cannot read ") + what +
                  ": it is not a regular file (a FIFO, device or socket)");
  if (st.st_size < 0 || uint64_t(st.st_size) > maxBytes)
    return at(ErrorId::file_too_large, path,
              std::string(what) + " is " + std::to_string(st.st_size) +
                  " bytes, above the limit of " + std::to_string(maxBytes));
  std::string bytes(size_t(st.st_size), '\0');
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(f.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      return at(ErrorId::file_unreadable, path,
                std::string("cannot read ") + what + ": " + std::strerror(errno));
    if (n == 0) break;  // shrank while being read: keep what is there
    done += size_t(n);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace fx
