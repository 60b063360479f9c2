#pragma once
// Shared by render, panel and gallery: loading a drawable state from a run folder, an XYZ
// file or a config, output-path checks, and the picture titles.

#include <filesystem>
#include <optional>
#include <string>

#include "analysis/analysis.hpp"
#include "render/render_options.hpp"
#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg::cli {

struct LoadedState {
  State state;
  std::optional<SceneConfig> config;  // known for run folders and configs
  std::string source;                 // what was read, for messages
};

// A finished run folder (final.xyz; config.toml when present) or an .xyz file. Throws
// InputError naming the folder/file (and the bad line of a state file).
LoadedState load_saved_state(const std::filesystem::path& input);
bool is_saved_state(const std::filesystem::path& input);  // a folder or an .xyz file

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

// Throws InputError (exit 2) unless the name of `out` ends in `extension` (".png", ".mp4";
// any case): the only format written to it.
void check_output_extension(const std::filesystem::path& out, const std::string& extension,
                            const std::string& option = "--out");

// Throws InputError (exit 2) unless `out` can be created: its folder exists and is a
// writable folder, `out` itself is not a folder, and check_output_extension passes.
// Checked before any work is done.
void check_output_path(const std::filesystem::path& out, const std::string& extension,
                       const std::string& option = "--out");

// check_output_path for a picture: the name ends in .png, .svg or .pdf (render/page/picture_file.hpp).
void check_picture_output(const std::filesystem::path& out, const std::string& option = "--out");

// "WxH" -> (W, H), each 16..16384; InputError otherwise.
std::pair<int, int> parse_size(const std::string& text);

// "DT   μ₁/μ₂ = 1   φ₁/φ₂ = 0.333   N = 300"
std::string scene_title(const SceneConfig& c);
// "t = 123 s"
std::string time_caption(const State& s);
// A state's figures for a cell caption: "⟨k₁⟩ = 3.29 · 40 clusters · seed 1" (clusters of
// two or more grains, as the cluster legend counts them).
std::string figures_caption(const analysis::Analysis& a, std::uint64_t seed);

}  // namespace mg::cli
