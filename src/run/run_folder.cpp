#include "run/run_folder.hpp"

#include <nlohmann/json.hpp>

#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/fnv_hash.hpp"
#include "core/text_file.hpp"
#include "io/xyz.hpp"

namespace mg::run {
namespace fs = std::filesystem;
namespace {

// The fields every reader of a summary needs: without any of them it is truncated or foreign.
const char* const kRequired[] = {"magrains_version", "mixture", "mix_ratio", "dipole_ratio", "seed", "n_grains",
                                 "n_type1", "steps", "simulated_time_s", "stop_reason", "wall_seconds", "analysis"};
const char* const kRequiredAnalysis[] = {"mean_degree", "mean_degree_type1", "mean_degree_type2", "edge_count",
                                         "cluster_count", "largest_cluster", "size_histogram", "shape_counts"};

// The content of dir/name, or nullopt with `why` set: "no NAME" when it is missing, else
// "NAME is not a regular file" (a FIFO, a device), "NAME is larger than N MiB", ...
std::optional<std::string> read_run_file(const fs::path& dir, const std::string& name, std::size_t max_bytes,
                                         std::string& why) {
  std::string problem;
  auto text = read_whole_file(dir / name, max_bytes, &problem);
  if (!text) why = problem == "missing" ? "no " + name : name + " is " + problem;
  return text;
}

}  // namespace

void begin_run_folder(const fs::path& dir) {
  ensure_directory(dir);
  std::error_code ec;
  fs::remove(dir / kSummaryFile, ec);
  if (ec) throw RuntimeFailure("cannot write " + (dir / kSummaryFile).string() + ": " + ec.message());
}

void write_run_folder(const fs::path& dir, const RunResult& r,
                      const std::vector<std::pair<std::string, std::string>>& extra_files) {
  begin_run_folder(dir);
  std::ostringstream xyz;
  io::write_xyz_frame(xyz, r.final_state, io::GrainLabels{r.analysis.cluster, r.analysis.degree});
  std::vector<std::pair<std::string, std::string>> files = {{"config.toml", to_toml(r.config)},
                                                            {"final.xyz", xyz.str()}};
  if (!r.series.empty()) files.emplace_back(kSeriesFile, series_csv(r.series));
  files.insert(files.end(), extra_files.begin(), extra_files.end());
  nlohmann::ordered_json manifest = nlohmann::ordered_json::object();
  for (const auto& [name, content] : files) {
    write_file_atomically(dir / name, content);
    manifest[name] = fnv1a_hex(content);
  }
  // trajectory.xyz, streamed during the run, goes into the manifest with the hash taken as it
  // was written; one this run did not write (an earlier run's) is removed, never left beside
  // this run's files to be drawn as its own.
  const fs::path trajectory = dir / kTrajectoryFile;
  if (!r.trajectory_path.empty() && r.trajectory_path.lexically_normal() == trajectory.lexically_normal()) {
    manifest[kTrajectoryFile] = r.trajectory_hash;
  } else if (std::error_code ec; fs::remove(trajectory, ec), ec) {
    throw RuntimeFailure("cannot remove " + trajectory.string() + " (an earlier run's): " + ec.message());
  }
  auto summary = nlohmann::ordered_json::parse(summary_json(r));
  summary["files"] = manifest;
  write_file_atomically(dir / kSummaryFile, summary.dump(2) + "\n");  // last: the folder is finished
}

std::optional<std::string> unlisted_reason(const fs::path& dir, const std::string& name) {
  const auto text = read_whole_file(dir / kSummaryFile, kMaxRunRecordBytes);
  if (!text) return "no " + std::string(kSummaryFile);
  const auto s = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (!s.is_object() || !s.contains("files")) return std::nullopt;  // a summary of a version before the manifest
  if (!s["files"].is_object() || !s["files"].contains(name))
    return name + " is not in the manifest of " + kSummaryFile + " (not this run's: an earlier run's, or put there)";
  return std::nullopt;
}

std::optional<std::string> unfinished_reason(const fs::path& dir, const std::string& config_hash) {
  std::string why;
  const auto summary_text = read_run_file(dir, kSummaryFile, kMaxRunRecordBytes, why);
  if (!summary_text) return why;
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(*summary_text);
  } catch (const nlohmann::json::exception&) {
    return std::string(kSummaryFile) + " is truncated or not JSON";
  }
  if (!s.is_object()) return std::string(kSummaryFile) + " is not a run summary";
  for (const char* k : kRequired)
    if (!s.contains(k)) return std::string(kSummaryFile) + " lacks " + k;
  if (!s["analysis"].is_object()) return std::string(kSummaryFile) + " lacks analysis";
  for (const char* k : kRequiredAnalysis)
    if (!s["analysis"].contains(k)) return std::string(kSummaryFile) + " lacks analysis." + k;
  const auto config = read_run_file(dir, "config.toml", kMaxRunRecordBytes, why);
  if (!config) return why;
  if (!config_hash.empty() && fnv1a_hex(*config) != config_hash) return std::string("config.toml is of another scene");
  if (!s.contains("files")) {  // a summary of a version before the manifest
    if (!fs::exists(dir / "final.xyz")) return std::string("no final.xyz");
    return std::nullopt;
  }
  if (!s["files"].is_object()) return std::string(kSummaryFile) + ": files is not an object";
  for (const auto& [name, hash] : s["files"].items()) {
    if (!hash.is_string() || name.find('/') != std::string::npos) return std::string(kSummaryFile) + ": bad files entry";
    const auto content = read_run_file(dir, name, kMaxRunFileBytes, why);
    if (!content) return why + " (summary.json names it)";
    if (fnv1a_hex(*content) != hash.get<std::string>()) return name + " does not match summary.json (another run's?)";
  }
  if (!s["files"].contains("config.toml") || !s["files"].contains("final.xyz"))
    return std::string(kSummaryFile) + ": files lacks config.toml or final.xyz";
  return std::nullopt;
}

}  // namespace mg::run
