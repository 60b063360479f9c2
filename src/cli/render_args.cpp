#include "cli/render_args.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "io/xyz.hpp"
#include "run/run_folder.hpp"

namespace mg::cli {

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

}  // namespace mg::cli
