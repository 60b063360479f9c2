#pragma once
// Shared by render, panel, gallery and movie: the helpers of the library layers they use
// (saved states, output checks, captions), and one moment of a trajectory.

#include <filesystem>
#include <optional>
#include <string>

#include "render/captions.hpp"
#include "render/page/picture_checks.hpp"
#include "run/saved_state.hpp"
#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg::cli {

using render::check_msaa;
using render::check_output_extension;
using render::check_output_path;
using render::check_picture_output;
using render::figures_caption;
using render::parse_size;
using render::scene_title;
using render::time_caption;
using run::is_saved_state;
using run::load_saved_state;
using run::LoadedState;

// One frame of a trajectory: RUN_DIR/trajectory.xyz (with RUN_DIR/config.toml) or a
// trajectory .xyz file, the frame nearest `time_s` or frame `frame` (exactly one given).
// The caption says which: "t = 4.00 s   frame 8 of 0..22 (nearest to 4.2 s)". InputError
// naming the file or the flag (no trajectory, a frame out of range).
struct TrajectoryMoment {
  State state;
  std::optional<SceneConfig> config;
  std::string caption;
};
TrajectoryMoment load_trajectory_moment(const std::filesystem::path& input, std::optional<double> time_s,
                                        std::optional<long long> frame);

}  // namespace mg::cli
