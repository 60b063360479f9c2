#include "sweep/sweep_points.hpp"

#include <cstdio>
#include <string_view>

#include "core/error.hpp"
#include "sweep/config_hash.hpp"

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

// parse_config reports an override as "--set KEY: KEY: what"; name the sweep file line instead.
[[noreturn]] void rethrow_at(const InputError& e, const std::string& key, const std::string& origin) {
  const std::string prefix = "--set " + key + ": ";
  std::string msg = e.what();
  if (msg.rfind(prefix, 0) == 0) msg = origin + ": " + msg.substr(prefix.size());
  throw InputError(msg);
}

}  // namespace

std::string name_piece(const std::string& key, const std::string& label) {
  if (key == "scene.mixture") return sanitize(label);
  if (key == "scene.dipole_ratio") return "mu" + sanitize(label);
  if (key == "scene.mix_ratio") return "phi" + sanitize(label);
  return sanitize(key.substr(key.find('.') + 1)) + "-" + sanitize(label);
}

std::vector<SweepPoint> expand_points(const SweepSpec& spec) {
  // Where each override came from, to name the sweep file line in messages.
  std::vector<std::string> base_sets;
  for (const auto& s : spec.inline_sets) base_sets.push_back(s.key + "=" + s.toml);
  std::uint64_t max_seed = 0;
  for (auto s : spec.seeds) max_seed = std::max(max_seed, s);
  const int seed_width = std::max(2, static_cast<int>(std::to_string(max_seed).size()));

  std::size_t combos = 1;
  for (const Axis& a : spec.axes) combos *= a.values.size();

  std::vector<SweepPoint> points;
  points.reserve(combos * spec.seeds.size());
  std::vector<SceneConfig> group_configs;  // validated once per combination (seed 0)
  std::vector<std::string> group_hashes;
  for (std::size_t si = 0; si < spec.seeds.size(); ++si) {
    for (std::size_t c = 0; c < combos; ++c) {
      // Mixed-radix digits of c, the last axis fastest.
      std::vector<std::size_t> digit(spec.axes.size());
      std::size_t rest = c;
      for (std::size_t a = spec.axes.size(); a-- > 0;) {
        digit[a] = rest % spec.axes[a].values.size();
        rest /= spec.axes[a].values.size();
      }
      SweepPoint p;
      p.index = static_cast<int>(points.size());
      p.seed = spec.seeds[si];
      if (si == 0) {
        std::vector<std::string> sets = base_sets;
        for (std::size_t a = 0; a < spec.axes.size(); ++a)
          sets.push_back(spec.axes[a].key + "=" + spec.axes[a].values[digit[a]].toml);
        sets.push_back("scene.seed=0");
        try {
          group_configs.push_back(parse_config(spec.base_text, spec.base_source, sets));
        } catch (const InputError& e) {
          // Name the axis or inline key whose value failed.
          std::string msg = e.what();
          for (std::size_t a = 0; a < spec.axes.size(); ++a)
            if (msg.rfind("--set " + spec.axes[a].key + ": ", 0) == 0) rethrow_at(e, spec.axes[a].key, spec.axes[a].origin);
          for (const auto& s : spec.inline_sets)
            if (msg.rfind("--set " + s.key + ": ", 0) == 0) rethrow_at(e, s.key, s.origin);
          throw InputError(spec.source + ": " + msg);
        }
        group_hashes.push_back(config_hash(group_configs.back()));
      }
      p.config = group_configs[c];
      p.config.seed = p.seed;
      p.hash = config_hash(p.config);
      p.group_hash = group_hashes[c];
      std::string group;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const auto& label = spec.axes[a].values[digit[a]].label;
        p.axes.emplace_back(spec.axes[a].key, label);
        group += (group.empty() ? "" : "_") + name_piece(spec.axes[a].key, label);
      }
      p.group = group;
      char seed_buf[32];
      std::snprintf(seed_buf, sizeof seed_buf, "_seed%0*llu", seed_width, static_cast<unsigned long long>(p.seed));
      p.name = group + seed_buf;
      points.push_back(std::move(p));
    }
  }
  return points;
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
