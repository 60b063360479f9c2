#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>

#include "core/error.hpp"

namespace mg {
namespace fs = std::filesystem;
namespace {

// Ten letters and digits from the kernel's random source (the clock when that fails).
std::string random_suffix() {
  static const char kChars[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  unsigned char bytes[10];
  if (::getrandom(bytes, sizeof bytes, 0) != static_cast<ssize_t>(sizeof bytes)) {
    auto t = static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
    t ^= static_cast<unsigned long long>(::getpid()) << 40;
    for (auto& b : bytes) b = static_cast<unsigned char>(t >>= 5);
  }
  std::string s;
  for (const unsigned char b : bytes) s += kChars[b % 36];
  return s;
}

}  // namespace

TemporaryFile::TemporaryFile(const fs::path& target, const fs::path& shown)
    : target_(target), shown_(shown.empty() ? target : shown) {
  const fs::path dir = target.parent_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = "." + target.filename().string() + ".tmp." + random_suffix();
    path_ = dir.empty() ? fs::path(name) : dir / name;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ >= 0) return;
    if (errno != EEXIST) break;
  }
  const int err = errno;
  path_.clear();
  done_ = true;  // nothing of ours to remove
  throw RuntimeFailure("cannot write " + shown_.string() + ": " + std::strerror(err));
}

void TemporaryFile::fail(int err) {
  discard();
  throw RuntimeFailure("cannot write " + shown_.string() + ": " + std::strerror(err ? err : EIO));
}

void TemporaryFile::write(std::string_view bytes) {
  if (fd_ < 0) fail(EBADF);
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void TemporaryFile::close(bool sync) {
  if (fd_ < 0) return;
  if (sync && ::fsync(fd_) != 0 && errno != EINVAL) fail(errno);
  synced_ = sync;
  const int r = ::close(fd_);
  fd_ = -1;
  if (r != 0) fail(errno);
}

void TemporaryFile::commit() {
  if (done_) fail(EBADF);
  if (fd_ >= 0) {
    close(/*sync=*/true);
  } else if (!synced_) {  // written by another opener of path()
    const int fd = ::open(path_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) fail(errno);
    const int err = ::fsync(fd) != 0 && errno != EINVAL ? errno : 0;
    ::close(fd);
    if (err) fail(err);
    synced_ = true;
  }
  std::error_code ec;
  fs::rename(path_, target_, ec);
  if (ec) {
    discard();
    throw RuntimeFailure("cannot write " + shown_.string() + ": " + ec.message());
  }
  done_ = true;
}

void TemporaryFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (done_) return;
  done_ = true;
  std::error_code ec;
  fs::remove(path_, ec);
}

void produce_file_atomically(const fs::path& target,
                             const std::function<void(const fs::path&)>& write) {
  TemporaryFile tmp(target);
  tmp.close();
  write(tmp.path());  // throws: the destructor removes the temporary file
  tmp.commit();
}

void write_file_atomically(const fs::path& target, std::string_view content) {
  TemporaryFile tmp(target);
  tmp.write(content);
  tmp.commit();
}

void write_files_atomically(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<std::unique_ptr<TemporaryFile>> tmps;  // removed by their destructors on a failure
  for (const auto& [target, content] : files) {
    tmps.push_back(std::make_unique<TemporaryFile>(target));
    tmps.back()->write(content);
    tmps.back()->close(/*sync=*/true);  // every one on disk before the first rename
  }
  for (auto& t : tmps) t->commit();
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
  try {
    ensure_directory(dir);
    TemporaryFile(dir / "probe", dir).discard();  // ".probe.tmp.XXXXXXXXXX", named as `dir` in messages
  } catch (...) {
    if (!created.empty()) fs::remove_all(created, ec);
    throw;
  }
  if (!created.empty()) fs::remove_all(created, ec);
}

}  // namespace mg
