#pragma once
// Every file the tool writes goes to a temporary name beside the target and is renamed
// into place once complete, so a killed process never leaves a truncated file under the
// real name.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace mg {

// The temporary name used for `target` ("dir/.name.tmp.PID").
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Writes `content` to `target` atomically. Throws RuntimeFailure with the path and the
// system's reason (e.g. "No space left on device") on any failure, leaving nothing behind.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// Calls `write(tmp_path)` to produce the file under a temporary name, then renames it to
// `target`. If `write` throws, the temporary file is removed and the exception rethrown.
void produce_file_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path&)>& write);

// Creates `dir` (and parents); throws RuntimeFailure naming it when that fails or when a
// file of that name is in the way.
void ensure_directory(const std::filesystem::path& dir);

// Checks that ensure_directory(dir) and writing into `dir` can succeed, by doing it: the
// folder is created when missing and a probe file written into it and removed; a folder
// created here is removed again, so nothing is left. Throws RuntimeFailure with the same
// messages as the real writes (a file in the way, a read-only or pseudo file system). For
// finding a bad output folder before a long computation rather than after it.
void check_directory_writable(const std::filesystem::path& dir);

}  // namespace mg
