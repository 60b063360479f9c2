#include "panel/run_index.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/fnv_hash.hpp"
#include "core/text_file.hpp"
#include "run/run_folder.hpp"
#include "sweep/statistics.hpp"

namespace mg::panel {
namespace fs = std::filesystem;

RunIndex::RunIndex(const std::vector<fs::path>& roots, int max_depth) {
  std::error_code ec;
  for (const fs::path& root : roots) {
    if (!fs::is_directory(root, ec)) continue;
    std::vector<std::pair<fs::path, int>> todo = {{root, 0}};
    while (!todo.empty()) {
      auto [dir, depth] = todo.back();
      todo.pop_back();
      if (const auto config = read_whole_file(dir / "config.toml", kMaxRunRecordBytes)) {
        by_hash_.emplace(fnv1a_hex(*config), dir);
        ++candidates_;
        continue;
      }
      if (depth >= max_depth) continue;
      std::vector<fs::path> subs;
      for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_directory(ec) && !e.is_symlink(ec)) subs.push_back(e.path());
      std::sort(subs.begin(), subs.end());  // the same folder wins every time
      for (auto it = subs.rbegin(); it != subs.rend(); ++it) todo.emplace_back(*it, depth + 1);
    }
  }
}

std::optional<fs::path> RunIndex::find(const std::string& config_hash) const {
  const auto [lo, hi] = by_hash_.equal_range(config_hash);
  for (auto it = lo; it != hi; ++it)
    if (run::run_folder_finished(it->second, config_hash)) return it->second;
  return std::nullopt;
}

RunFigures read_run_figures(const fs::path& dir) {
  const auto text = read_whole_file(dir / run::kSummaryFile, kMaxRunRecordBytes);
  try {
    if (!text) throw std::runtime_error("no summary.json");
    const auto j = nlohmann::json::parse(*text);
    RunFigures f;
    f.k1 = j.at("analysis").at("mean_degree_type1").get<double>();
    if (j.contains("cpu_seconds")) f.cpu_s = j.at("cpu_seconds").get<double>();
    return f;
  } catch (const std::exception& e) {
    throw InputError(dir.string() + ": summary.json: no analysis.mean_degree_type1 (" + std::string(e.what()) + ")");
  }
}

std::size_t representative_index(const std::vector<double>& k1) {
  const double median = sweep::median(k1);
  std::size_t best = 0;
  for (std::size_t i = 1; i < k1.size(); ++i)
    if (std::abs(k1[i] - median) < std::abs(k1[best] - median)) best = i;
  return best;
}

}  // namespace mg::panel
