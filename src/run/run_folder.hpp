#pragma once
// A run folder changes as a whole. summary.json is its manifest, written last: it names
// the files of the run with their content hashes, and a folder counts as finished only when
// summary.json is complete and every file it names is there with that hash. Writing starts
// by removing summary.json, so a rerun stopped halfway (a full disk, a kill) leaves a folder
// every reader refuses, never new files beside old ones read as one run.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run/run_scene.hpp"

namespace mg::run {

inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kSeriesFile = "series.csv";
inline constexpr const char* kTrajectoryFile = "trajectory.xyz";

// Makes `dir` and marks it unfinished (removes summary.json) before its files change.
void begin_run_folder(const std::filesystem::path& dir);

// Writes config.toml, final.xyz, series.csv when the run recorded its series (r.series) and
// `extra_files` (name, content), then summary.json with their hashes, and with the hash of
// trajectory.xyz when the run streamed it into `dir` (r.trajectory_path); a trajectory.xyz
// of an earlier run is removed. Each file is written atomically; throws RuntimeFailure on
// an unwritable folder.
void write_run_folder(const std::filesystem::path& dir, const RunResult& r,
                      const std::vector<std::pair<std::string, std::string>>& extra_files = {});

// Why `dir` is not a finished run folder ("no summary.json", "final.xyz does not match
// summary.json", ...), or nullopt when it is one, of the config with hash `config_hash`
// when that is given. A summary.json of a version before the manifest (no "files") is
// accepted when it parses and config.toml and final.xyz are present.
std::optional<std::string> unfinished_reason(const std::filesystem::path& dir, const std::string& config_hash = "");
// Why `name` of the finished run folder `dir` is not the run's: it is not in the manifest of
// summary.json (a summary of a version before the manifest lists nothing: nullopt).
std::optional<std::string> unlisted_reason(const std::filesystem::path& dir, const std::string& name);
inline bool run_folder_finished(const std::filesystem::path& dir, const std::string& config_hash = "") {
  return !unfinished_reason(dir, config_hash);
}

}  // namespace mg::run
