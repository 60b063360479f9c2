#pragma once
// Finished run folders under given roots, found by content: the hash of their config.toml
// (run/config_hash.hpp) and the batch runner's test of a finished folder
// (run::run_folder_finished: a complete summary.json whose files match). A cell whose scene
// ran anywhere under the roots (a sweep's folder, earlier panels) is drawn from that folder.

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mg::panel {

class RunIndex {
 public:
  // Walks each root (missing roots are skipped) down to `max_depth` folders; a folder with a
  // config.toml is a candidate and is not descended into.
  explicit RunIndex(const std::vector<std::filesystem::path>& roots, int max_depth = 4);
  // A finished run folder of the config with this hash, or nullopt.
  std::optional<std::filesystem::path> find(const std::string& config_hash) const;
  std::size_t candidates() const { return candidates_; }

 private:
  std::multimap<std::string, std::filesystem::path> by_hash_;  // fnv1a_hex of config.toml -> folder
  std::size_t candidates_ = 0;
};

// The figures of a finished run folder's summary.json the panel needs. InputError naming
// the folder when they are missing.
struct RunFigures {
  double k1 = 0;     // <k_1> (analysis.mean_degree_type1)
  double cpu_s = 0;  // the run's CPU seconds (0 in summaries older than the field)
};
RunFigures read_run_figures(const std::filesystem::path& dir);

// The representative seed: the index of the value nearest the median of `k1` (the mean of the
// middle two for an even count), the first of equals. `k1` must not be empty.
std::size_t representative_index(const std::vector<double>& k1);

}  // namespace mg::panel
