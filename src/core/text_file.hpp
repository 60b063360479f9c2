#pragma once
// Reading an input file whole, with a size cap: a folder, a device (/dev/zero), a FIFO or a
// file above the cap is refused with one line naming it, instead of reading without limit or
// waiting forever. Files are opened with O_NONBLOCK and checked with fstat, so a FIFO put
// where a file is expected is refused, never waited on.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace mg {

// The cap of a TOML input (scene config, sweep, check tolerances, panel grid): 4 MiB, far
// above any real one (a config of 5000 explicit grains is about 0.6 MiB).
inline constexpr std::size_t kMaxTomlBytes = std::size_t{4} << 20;
// The cap of a run folder's small records (summary.json, config.hash, point.json,
// config.toml): 16 MiB, far above any real one (a summary of 5000 grains is a few kB).
inline constexpr std::size_t kMaxRunRecordBytes = std::size_t{16} << 20;
// The cap of any other file of a run folder (final.xyz, series.csv, trajectory.xyz): 2 GiB,
// the cap of a state file.
inline constexpr std::size_t kMaxRunFileBytes = std::size_t{2} << 30;

// The text of `path`. `what` names the kind of file in messages ("config file"). Throws
// InputError "PATH: cannot open WHAT", "PATH: is a folder, not a WHAT", "PATH: not a
// regular file (a WHAT must be one)" or "PATH: larger than N MiB, too large for a WHAT".
std::string read_text_file(const std::filesystem::path& path, std::string_view what, std::size_t max_bytes);

// The whole content of `path` (a file of a run folder, which this program wrote), or nullopt
// when it is missing, cannot be read, is not a regular file or is above `max_bytes`; then
// `problem`, when given, says which: "missing", "cannot be read", "not a regular file",
// "larger than N MiB".
std::optional<std::string> read_whole_file(const std::filesystem::path& path, std::size_t max_bytes,
                                           std::string* problem = nullptr);

}  // namespace mg
