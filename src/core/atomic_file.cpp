#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace mg {
namespace fs = std::filesystem;

fs::path temporary_path_for(const fs::path& target) {
  fs::path dir = target.parent_path();
  std::string name = "." + target.filename().string() + ".tmp." + std::to_string(::getpid());
  return dir.empty() ? fs::path(name) : dir / name;
}

void produce_file_atomically(const fs::path& target,
                             const std::function<void(const fs::path&)>& write) {
  const fs::path tmp = temporary_path_for(target);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw RuntimeFailure("cannot write " + target.string() + ": " + ec.message());
  }
}

void write_file_atomically(const fs::path& target, std::string_view content) {
  produce_file_atomically(target, [&](const fs::path& tmp) {
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(errno));
    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
      ssize_t n = ::write(fd, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        int err = errno;
        ::close(fd);
        throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(err));
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 && errno != EINVAL) {
      int err = errno;
      ::close(fd);
      throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(err));
    }
    if (::close(fd) != 0)
      throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(errno));
  });
}

void ensure_directory(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw RuntimeFailure("cannot create folder " + dir.string() + ": a file of that name is in the way");
  fs::create_directories(dir, ec);
  if (ec) throw RuntimeFailure("cannot create folder " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir)) throw RuntimeFailure("cannot create folder " + dir.string() + ": a file of that name is in the way");
}

void check_directory_writable(const fs::path& dir) {
  if (dir.empty()) throw RuntimeFailure("cannot create folder \"\": an empty path names no folder");
  std::error_code ec;
  // The outermost missing ancestor: removing it undoes everything created here.
  fs::path created;
  for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created = p;
    if (p == p.parent_path()) break;
  }
  const fs::path probe = dir / (".probe.tmp." + std::to_string(::getpid()));
  try {
    ensure_directory(dir);
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw RuntimeFailure("cannot write " + dir.string() + ": " + std::strerror(errno));
    ::close(fd);
  } catch (...) {
    if (!created.empty()) fs::remove_all(created, ec);
    throw;
  }
  fs::remove(probe, ec);
  if (!created.empty()) fs::remove_all(created, ec);
}

}  // namespace mg
