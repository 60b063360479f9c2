#include "cli/render_args.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "io/xyz.hpp"
#include "render/page/picture_file.hpp"
#include "run/run_folder.hpp"

namespace mg::cli {

bool is_saved_state(const std::filesystem::path& input) {
  return std::filesystem::is_directory(input) || input.extension() == ".xyz";
}

LoadedState load_saved_state(const std::filesystem::path& input) {
  LoadedState out;
  if (std::filesystem::is_directory(input)) {
    const auto xyz = input / "final.xyz";
    // A folder half rewritten (a rerun stopped by a full disk) is refused as a whole.
    if (const auto why = run::unfinished_reason(input))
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

TrajectoryMoment load_trajectory_moment(const std::filesystem::path& input, std::optional<double> time_s,
                                        std::optional<long long> frame) {
  const bool folder = std::filesystem::is_directory(input);
  const auto xyz = folder ? input / "trajectory.xyz" : input;
  if (folder)
    if (const auto why = run::unfinished_reason(input))
      throw InputError(input.string() + ": not a finished run folder (" + *why + ")");
  if (!std::filesystem::exists(xyz))
    throw InputError(folder ? input.string() + ": no trajectory.xyz (run with --set output.trajectory_every_steps=N)"
                            : input.string() + ": no such file");
  if (folder)  // verified with the folder above when listed; one not listed is another run's
    if (const auto why = run::unlisted_reason(input, run::kTrajectoryFile)) throw InputError(input.string() + ": " + *why);
  const std::vector<State> frames = io::read_xyz_frames(xyz);
  std::size_t k = 0;
  if (frame) {
    if (*frame >= static_cast<long long>(frames.size()))
      throw InputError("--frame " + std::to_string(*frame) + ": " + xyz.string() + " has " +
                       std::to_string(frames.size()) + (frames.size() == 1 ? " frame" : " frames") + " (0.." +
                       std::to_string(frames.size() - 1) + ")");
    k = static_cast<std::size_t>(*frame);
  } else {
    k = io::nearest_frame(frames, *time_s);
  }
  TrajectoryMoment m;
  m.state = frames[k];
  const auto toml = (folder ? input : input.parent_path()) / "config.toml";
  if (std::filesystem::exists(toml)) m.config = load_config_file(toml.string());
  char buf[128];
  std::snprintf(buf, sizeof buf, "t = %.2f s   frame %zu of 0..%zu", m.state.time_s, k, frames.size() - 1);
  m.caption = buf;
  if (time_s) {
    std::snprintf(buf, sizeof buf, " (nearest to %.3g s)", *time_s);
    m.caption += buf;
  }
  return m;
}

void check_output_extension(const std::filesystem::path& out, const std::string& extension, const std::string& option) {
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != extension)
    throw InputError(option + " " + out.string() + ": the file name must end in " + extension + " (the only format written)");
}

namespace {
// The checks of check_output_path that do not depend on the format.
void check_output_location(const std::filesystem::path& out, const std::string& option) {
  if (std::filesystem::is_directory(out))
    throw InputError(option + " " + out.string() + ": is a folder, expected a file name");
  const auto dir = out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path();
  if (!std::filesystem::is_directory(dir))
    throw InputError(option + " " + out.string() + ": folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(option + " " + out.string() + ": folder " + dir.string() + " is not writable");
}
}  // namespace

void check_output_path(const std::filesystem::path& out, const std::string& extension, const std::string& option) {
  if (out.empty()) throw InputError(option + ": empty path");
  check_output_extension(out, extension, option);
  check_output_location(out, option);
}

void check_picture_output(const std::filesystem::path& out, const std::string& option) {
  if (out.empty()) throw InputError(option + ": empty path");
  if (!render::picture_format(out))
    throw InputError(option + " " + out.string() + ": the file name must end in .png, .svg or .pdf");
  check_output_location(out, option);
}

std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > 16384 || h > 16384)
    throw InputError("--size '" + text + "': expected WxH with 16 <= W, H <= 16384, e.g. 1920x1080");
  return {w, h};
}

std::string scene_title(const SceneConfig& c) {
  return c.mixture + "   μ₁/μ₂ = " + ratio_text(c.dipole_ratio) + "   φ₁/φ₂ = " + ratio_text(c.mix_ratio) +
         "   N = " + std::to_string(c.total_grains());
}

std::string figures_caption(const analysis::Analysis& a, std::uint64_t seed) {
  const int clusters = analysis::cluster_counts(a).clusters;
  char buf[96];
  std::snprintf(buf, sizeof buf, "⟨k₁⟩ = %.2f · %d clusters · seed %llu", a.mean_degree_type1, clusters,
                static_cast<unsigned long long>(seed));
  return buf;
}

std::string time_caption(const State& s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.2f s", s.time_s);  // as the movie and the frame captions give it
  return buf;
}

}  // namespace mg::cli
