#include "core/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "core/error.hpp"

namespace mg {
namespace {

enum class Refusal { None, Missing, Unreadable, Folder, NotRegular, TooLarge };

// Reads `path` whole into `text` when it is a regular file of at most `max_bytes`. Opened
// non-blocking (a FIFO does not wait for a writer) and checked with fstat on the open file.
Refusal read_regular_file(const std::filesystem::path& path, std::size_t max_bytes, std::string& text) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return errno == ENOENT || errno == ENOTDIR ? Refusal::Missing : Refusal::Unreadable;
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return Refusal::Unreadable;
  if (S_ISDIR(st.st_mode)) return Refusal::Folder;
  if (!S_ISREG(st.st_mode)) return Refusal::NotRegular;
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) return Refusal::TooLarge;
  text.assign(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {  // the file may have grown since fstat: read on, up to the cap
      if (text.size() > max_bytes) return Refusal::TooLarge;
      text.resize(std::min(max_bytes + 1, text.size() + 65536));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Refusal::Unreadable;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes) return Refusal::TooLarge;
  text.resize(got);
  return Refusal::None;
}

std::string mib(std::size_t bytes) {
  return bytes < (std::size_t{1} << 20) ? std::to_string(bytes) + " bytes" : std::to_string(bytes >> 20) + " MiB";
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path, std::string_view what, std::size_t max_bytes) {
  const std::string name = path.string(), kind(what);
  std::string text;
  switch (read_regular_file(path, max_bytes, text)) {
    case Refusal::None: return text;
    case Refusal::Missing:
    case Refusal::Unreadable: throw InputError(name + ": cannot open " + kind);
    // A folder opens as an empty stream on Linux, which would read as an empty file.
    case Refusal::Folder: throw InputError(name + ": is a folder, not a " + kind);
    case Refusal::NotRegular: throw InputError(name + ": not a regular file (a " + kind + " must be one)");
    case Refusal::TooLarge: throw InputError(name + ": larger than " + mib(max_bytes) + ", too large for a " + kind);
  }
  throw InputError(name + ": cannot read " + kind);
}

std::optional<std::string> read_whole_file(const std::filesystem::path& path, std::size_t max_bytes,
                                           std::string* problem) {
  std::string text, why;
  switch (read_regular_file(path, max_bytes, text)) {
    case Refusal::None: return text;
    case Refusal::Missing: why = "missing"; break;
    case Refusal::Unreadable: why = "cannot be read"; break;
    case Refusal::Folder:
    case Refusal::NotRegular: why = "not a regular file"; break;
    case Refusal::TooLarge: why = "larger than " + mib(max_bytes); break;
  }
  if (problem) *problem = why;
  return std::nullopt;
}

}  // namespace mg
