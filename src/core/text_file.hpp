#pragma once
// Reading an input file whole, with a size cap: a folder, a device (/dev/zero), a FIFO or a
// file above the cap is refused with one line naming it, instead of reading without limit.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace mg {

// The cap of a TOML input (scene config, sweep, check tolerances, panel grid): 4 MiB, far
// above any real one (a config of 5000 explicit grains is about 0.6 MiB).
inline constexpr std::size_t kMaxTomlBytes = std::size_t{4} << 20;

// The text of `path`. `what` names the kind of file in messages ("config file"). Throws
// InputError "PATH: cannot open WHAT", "PATH: is a folder, not a WHAT", "PATH: not a
// regular file (a WHAT must be one)" or "PATH: larger than N MiB, too large for a WHAT".
std::string read_text_file(const std::filesystem::path& path, std::string_view what, std::size_t max_bytes);

// The whole content of `path`, or nullopt when it cannot be opened or read. No cap: for the
// files of a run folder, which this program wrote itself.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

}  // namespace mg
