#pragma once
// Every file the tool writes goes to a temporary name beside the target and is renamed
// into place once complete, so a killed process never leaves a truncated file under the
// real name. The temporary name is unpredictable and created exclusively (O_CREAT|O_EXCL|
// O_NOFOLLOW), so a symlink or a file planted in the output folder is never written through.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mg {

// The streaming form, for a file written piece by piece (a trajectory, a PDF from Cairo) or
// by a library that opens a path itself (libavformat, gnuplot): a file created exclusively
// under an unpredictable hidden name beside `target` ("dir/.NAME.tmp.XXXXXXXXXX", ten random
// letters and digits; a new name is drawn when one is taken). commit() syncs it to disk and
// renames it onto the target; the destructor (or discard()) removes it unless committed.
// Every failure throws RuntimeFailure "cannot write SHOWN: <the system's reason>" (SHOWN:
// the target unless given).
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& target, const std::filesystem::path& shown = {});
  ~TemporaryFile() { discard(); }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& target() const { return target_; }
  // Writes all of `bytes` at the end of the file (open until close()).
  void write(std::string_view bytes);
  // Closes the file, after an fsync when `sync`; for a writer that opens path() itself.
  void close(bool sync = false);
  // Syncs the file (when close() did not: reopened for that when a writer closed it), then
  // renames it onto the target: a crash leaves the old content or the new, never an empty file.
  void commit();
  // Closes and removes the temporary file (nothing when committed).
  void discard() noexcept;

 private:
  [[noreturn]] void fail(int err);
  std::filesystem::path target_, shown_, path_;
  int fd_ = -1;
  bool synced_ = false, done_ = false;
};

// The whole-content forms, built on TemporaryFile.

// Writes `content` to `target` atomically. Throws RuntimeFailure with the path and the
// system's reason (e.g. "No space left on device") on any failure, leaving nothing behind.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// Writes a set of files as one: each (target, content) to a temporary file first, and only
// when every one is written and synced are they renamed into place. A failure while writing
// (a full disk) leaves every target as it was. (The renames themselves need no space.)
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// Calls `write(tmp_path)` to produce the file under a temporary name (a TemporaryFile, created
// empty and closed: `write` opens it itself, e.g. a library that takes a path), then commits
// it to `target`. If `write` throws, the temporary file is removed and the exception rethrown.
void produce_file_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path&)>& write);

// Creates `dir` (and parents); throws RuntimeFailure naming it when that fails or when a
// file of that name is in the way.
void ensure_directory(const std::filesystem::path& dir);

// Checks that ensure_directory(dir) and writing into `dir` can succeed, by doing it: the
// folder is created when missing and a probe file (a TemporaryFile) written into it and
// removed; a folder created here is removed again, so nothing is left, and no file that was
// there is opened. Throws RuntimeFailure with the same messages as the real writes (a file in
// the way, a read-only or pseudo file system). For finding a bad output folder before a long
// computation rather than after it.
void check_directory_writable(const std::filesystem::path& dir);

}  // namespace mg
