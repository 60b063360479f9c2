#pragma once
// A sweep's run folder: the `run` outputs plus point.json (which point it is) and config.hash
// (the hash of config.toml), both in the manifest of summary.json (run/run_folder.hpp). A
// folder counts as finished only when it is a finished run folder of the point's resolved
// config (run::run_folder_finished) with its point.json.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sweep/sweep_points.hpp"

namespace mg::sweep {

inline constexpr const char* kHashFile = "config.hash";
inline constexpr const char* kPointFile = "point.json";

// True when `dir` holds a finished run of exactly the config with hash `hash`.
bool run_finished(const std::filesystem::path& dir, const std::string& hash);
// point.json text for p.
std::string point_json(const SweepPoint& p);

// One finished run as read back from its folder: the row of results.csv.
struct RunRecord {
  std::filesystem::path dir;
  std::string group, group_hash, hash;
  std::vector<std::pair<std::string, std::string>> axes;  // (scene key, label), seed excluded
  std::uint64_t seed = 0;
  std::string mixture;
  double dipole_ratio = 0, mix_ratio = 0;
  int n_grains = 0, n_type1 = 0;
  double k = 0, k1 = 0, k2 = 0;  // <k>, <k_1>, <k_2>
  int contacts = 0, mixed_contacts = 0;
  int cluster_count = 0, largest_cluster = 0;
  double monomer_fraction = 0, dimer_fraction = 0;
  int shape_counts[5] = {0, 0, 0, 0, 0};  // monomer, dimer, globular, linear, branched
  double psi4 = 0, psi6 = 0;              // global |<psi_n>| (docs/analysis.md)
  double psi4_local = 0, psi6_local = 0;  // mean local |psi_n(i)|
  long long steps = 0;
  double simulated_time_s = 0;
  std::string stop_reason;
  double wall_seconds = 0;
  double cpu_seconds = std::numeric_limits<double>::quiet_NaN();  // NaN in summaries older than the field
  std::vector<int> size_histogram;  // size_histogram[s]: clusters of s grains
};

inline const char* const kShapeNames[5] = {"monomer", "dimer", "globular", "linear", "branched"};

// Reads a finished run folder (point.json, summary.json, config.hash matching config.toml).
// Returns nullopt for an unfinished or foreign folder; throws InputError for a corrupt one.
std::optional<RunRecord> read_run_record(const std::filesystem::path& dir);

// Replaces the analysis figures of `r` (k, contacts, clusters, shape counts, psi_n, the size
// histogram) by this build's analysis of its folder's final.xyz, read with its config.toml,
// instead of the figures summary.json holds (docs/sweeps.md, "collect --reanalyse"). Throws
// InputError when final.xyz is missing, unreadable or not this run's (its grain or type-1
// count differs from summary.json's).
void reanalyse_run_record(RunRecord& r);
// The same check for a folder read_run_record skipped: throws InputError when `dir` holds
// point.json and summary.json but its final.xyz is missing or not the one summary.json names
// (a run --reanalyse cannot remake, rather than a run still under way, which has no summary).
void refuse_unreadable_final_state(const std::filesystem::path& dir);

}  // namespace mg::sweep
