#pragma once
// An advisory lock (flock) on a run folder while a run is done into it, so that processes
// sharing an output folder (two sweeps into one --out) never run into one folder at once:
// the second waits, then finds the folder finished (reused when it is its own scene's) or
// holding another scene's run (refused, run/batch.cpp). The lock is on the folder itself, so
// no file is left behind; where the file system has no locks, runs go unlocked as before.

#include <filesystem>
#include <functional>

namespace mg::run {

class FolderLock {
 public:
  // Creates `dir` (ensure_directory) and locks it, waiting (polling every 0.1 s) while another
  // process holds it; gives up, unlocked, when `stop()` becomes true.
  FolderLock(const std::filesystem::path& dir, const std::function<bool()>& stop);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  bool waited() const { return waited_; }  // another process held it first

 private:
  int fd_ = -1;
  bool waited_ = false;
};

}  // namespace mg::run
