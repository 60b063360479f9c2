#include "sweep/sweep_points.hpp"

#include <cstdio>
#include <map>
#include <string_view>

#include "core/error.hpp"
#include "run/config_hash.hpp"
#include "scene/placement.hpp"

namespace mg::sweep {
namespace {

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '-' || c == '+';
    out += ok ? c : '_';
  }
  return out;
}

// A folder name longer than this is refused by Linux file systems (NAME_MAX).
constexpr std::size_t kMaxNameBytes = 255;

// The value index of each axis at combination c, the last axis fastest (mixed radix).
std::vector<std::size_t> digits_of(const SweepSpec& spec, std::size_t c) {
  std::vector<std::size_t> digit(spec.axes.size());
  for (std::size_t a = spec.axes.size(); a-- > 0;) {
    digit[a] = c % spec.axes[a].values.size();
    c /= spec.axes[a].values.size();
  }
  return digit;
}

// Two values of an axis that resolve to the same scene ([1, 1.0]) would run one scene twice
// and count it twice: refused. Two distinct scenes with the same folder name ([0.5,
// 0.5000001], labelled alike) would share a folder: each gets its scene's hash added.
// `names` are the group names of the combinations, renamed in place.
void name_groups(const SweepSpec& spec, const std::vector<SceneConfig>& configs, const std::vector<std::string>& hashes,
                 std::vector<std::string>& names) {
  std::map<std::string, std::size_t> by_scene;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    auto [it, fresh] = by_scene.emplace(to_toml(configs[c]), c);
    if (fresh) continue;
    const auto first = digits_of(spec, it->second), again = digits_of(spec, c);
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
      if (first[a] != again[a])
        throw InputError(spec.axes[a].origin + ": sweep." + spec.axes[a].key.substr(spec.axes[a].key.find('.') + 1) +
                         ": values " + excerpt(spec.axes[a].values[first[a]].toml) + " and " +
                         excerpt(spec.axes[a].values[again[a]].toml) + " give the same scene; list it once");
  }
  std::map<std::string, int> uses;
  for (const auto& n : names) ++uses[n];
  for (std::size_t c = 0; c < names.size(); ++c)
    if (uses[names[c]] > 1) names[c] += "_h" + hashes[c].substr(0, 8);
}

}  // namespace

std::string name_piece(const std::string& key, const std::string& label) {
  if (key == "scene.mixture") return sanitize(label);
  if (key == "scene.dipole_ratio") return "mu" + sanitize(label);
  if (key == "scene.mix_ratio") return "phi" + sanitize(label);
  return sanitize(key.substr(key.find('.') + 1)) + "-" + sanitize(label);
}

std::vector<SweepPoint> expand_points(const SweepSpec& spec) {
  // Each override with the sweep file line it came from, named in messages.
  std::vector<Override> base_sets;
  for (const auto& s : spec.inline_sets) base_sets.push_back({s.key + "=" + s.toml, s.origin});
  std::uint64_t max_seed = 0;
  for (auto s : spec.seeds) max_seed = std::max(max_seed, s);
  const int seed_width = std::max(2, static_cast<int>(std::to_string(max_seed).size()));

  // Refused before anything is allocated: a sweep's size is the product of its axes.
  double total = static_cast<double>(spec.seeds.size());
  std::size_t combos = 1;
  for (const Axis& a : spec.axes) {
    combos *= a.values.size();
    total *= static_cast<double>(a.values.size());
  }
  if (total > static_cast<double>(kMaxPoints)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": sweep: %.0f runs (%zu combinations of the axes x %zu seeds); at most %zu", total,
                  combos, spec.seeds.size(), kMaxPoints);
    throw InputError(spec.source + buf);
  }

  std::vector<SweepPoint> points;
  points.reserve(combos * spec.seeds.size());
  std::vector<SceneConfig> group_configs;  // validated once per combination (seed 0)
  std::vector<std::string> group_hashes;
  std::vector<std::string> group_names;    // unique per distinct resolved scene
  for (std::size_t si = 0; si < spec.seeds.size(); ++si) {
    for (std::size_t c = 0; c < combos; ++c) {
      const std::vector<std::size_t> digit = digits_of(spec, c);
      SweepPoint p;
      p.index = static_cast<int>(points.size());
      p.seed = spec.seeds[si];
      if (si == 0) {
        std::vector<Override> sets = base_sets;
        for (std::size_t a = 0; a < spec.axes.size(); ++a)
          sets.push_back({spec.axes[a].key + "=" + spec.axes[a].values[digit[a]].toml, spec.axes[a].origin});
        sets.push_back({"scene.seed=0", spec.source + ": sweep.seeds"});
        try {
          group_configs.push_back(parse_config_located(spec.base_text, spec.base_source, sets));
        } catch (const InputError& e) {
          // Messages of an override already name its sweep file line; the others get the file.
          const std::string msg = e.what();
          bool located = msg.rfind(spec.source, 0) == 0;
          for (const Axis& a : spec.axes) located = located || msg.rfind(a.origin + ": ", 0) == 0;
          if (located) throw;
          throw InputError(spec.source + ": " + msg);
        }
        group_hashes.push_back(run::config_hash(group_configs.back()));
      }
      p.config = group_configs[c];
      p.config.seed = p.seed;
      p.hash = run::config_hash(p.config);
      p.group_hash = group_hashes[c];
      std::string group;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const auto& label = spec.axes[a].values[digit[a]].label;
        p.axes.emplace_back(spec.axes[a].key, label);
        group += (group.empty() ? "" : "_") + name_piece(spec.axes[a].key, label);
      }
      if (si == 0) group_names.push_back(group);
      points.push_back(std::move(p));
    }
    if (si == 0) name_groups(spec, group_configs, group_hashes, group_names);
  }
  for (SweepPoint& p : points) {
    p.group = group_names[static_cast<std::size_t>(p.index) % combos];
    char seed_buf[32];
    std::snprintf(seed_buf, sizeof seed_buf, "_seed%0*llu", seed_width, static_cast<unsigned long long>(p.seed));
    p.name = p.group + seed_buf;
    if (p.name.size() > kMaxNameBytes)
      throw InputError(spec.source + ": sweep: the run folder name " + excerpt(p.name, 60) + " is " +
                       std::to_string(p.name.size()) + " bytes; at most " + std::to_string(kMaxNameBytes) +
                       " (shorten the axis values)");
  }
  return points;
}

void check_placement(const std::vector<SweepPoint>& points, const std::string& source) {
  for (const SweepPoint& p : points) {
    try {
      initial_state(p.config);
    } catch (const InputError& e) {
      throw InputError(source + ": point " + p.name + ": " + e.what());
    }
  }
}

Shard parse_shard(const std::string& text) {
  const std::string where = "--shard " + text + ": ";
  const auto slash = text.find('/');
  int i = 0, n = 0;
  try {
    std::size_t used_i = 0, used_n = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    i = std::stoi(text.substr(0, slash), &used_i);
    n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError(where + "expected I/N with integers 1 <= I <= N, e.g. --shard 2/8");
  }
  if (n < 1) throw InputError(where + "N must be at least 1 (got " + std::to_string(n) + ")");
  if (i < 1 || i > n)
    throw InputError(where + "I must be between 1 and N = " + std::to_string(n) + " (got " + std::to_string(i) + ")");
  return {i, n};
}

std::vector<SweepPoint> select_shard(const std::vector<SweepPoint>& points, const Shard& shard) {
  std::vector<SweepPoint> out;
  for (const auto& p : points)
    if (p.index % shard.count == shard.index - 1) out.push_back(p);
  return out;
}

}  // namespace mg::sweep
