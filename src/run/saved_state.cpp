#include "run/saved_state.hpp"

#include "core/error.hpp"
#include "io/xyz.hpp"
#include "run/run_folder.hpp"

namespace mg::run {

bool is_saved_state(const std::filesystem::path& input) {
  return std::filesystem::is_directory(input) || input.extension() == ".xyz";
}

LoadedState load_saved_state(const std::filesystem::path& input) {
  LoadedState out;
  if (std::filesystem::is_directory(input)) {
    const auto xyz = input / "final.xyz";
    // A folder half rewritten (a rerun stopped by a full disk) is refused as a whole.
    if (const auto why = unfinished_reason(input))
      throw InputError(input.string() + ": not a finished run folder (" + *why + ")");
    out.state = io::read_xyz_file(xyz);
    out.source = xyz.string();
    const auto toml = input / "config.toml";
    if (std::filesystem::exists(toml)) out.config = load_config_file(toml.string());
    return out;
  }
  if (!std::filesystem::exists(input)) throw InputError(input.string() + ": no such file or folder");
  out.state = io::read_xyz_file(input);
  out.source = input.string();
  return out;
}

}  // namespace mg::run
