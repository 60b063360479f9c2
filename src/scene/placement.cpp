#include "scene/placement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace mg {
namespace {

Grain make_grain(const std::vector<GrainType>& types, int type) {
  const GrainType& t = types[static_cast<std::size_t>(type - 1)];
  Grain g;
  g.type = type;
  g.shape = t.shape;
  g.density_kgpm2 = t.density_kgpm2;
  g.mu = t.moment;
  return g;
}

// The type of grain i when the types come in order: the first N_1 type 1, the next N_2 type 2, ...
std::vector<int> types_in_order(const std::vector<GrainType>& types) {
  std::vector<int> out;
  for (std::size_t t = 0; t < types.size(); ++t)
    out.insert(out.end(), static_cast<std::size_t>(types[t].count), static_cast<int>(t) + 1);
  return out;
}

// Uniform grid of cells holding grain indices, for the overlap test of the placement.
class PlacementGrid {
 public:
  PlacementGrid(double half_extent_d, double cell_d)
      : origin_(-half_extent_d), cell_(cell_d), n_(static_cast<int>(std::ceil(2 * half_extent_d / cell_d)) + 1),
        cells_(static_cast<std::size_t>(n_) * n_) {}
  void add(int index, double x, double y) { cells_[slot(x, y)].push_back(index); }
  template <class F>
  bool any_near(double x, double y, F&& overlaps) const {
    const int cx = coord(x), cy = coord(y);
    for (int i = std::max(cx - 1, 0); i <= std::min(cx + 1, n_ - 1); ++i)
      for (int j = std::max(cy - 1, 0); j <= std::min(cy + 1, n_ - 1); ++j)
        for (int k : cells_[static_cast<std::size_t>(i) * n_ + j])
          if (overlaps(k)) return true;
    return false;
  }

 private:
  int coord(double v) const { return std::clamp(static_cast<int>((v - origin_) / cell_), 0, n_ - 1); }
  std::size_t slot(double x, double y) const { return static_cast<std::size_t>(coord(x)) * n_ + coord(y); }
  double origin_, cell_;
  int n_;
  std::vector<std::vector<int>> cells_;
};

// The authors' start: centres uniform in the axis-aligned square of half-side 0.707107 R (R the
// arena's circumradius) with no overlap test, angles uniform in [-pi, pi), drawn in the order
// x, y, angle per grain, type 1 first. The settle steps of the simulation push overlaps apart.
void place_like_the_authors(const SceneConfig& c, const std::vector<GrainType>& types, State& s) {
  Rng rng(c.seed);
  const double h = kAuthorsSquareHalfSide_R * s.arena.circumradius_d;
  const std::vector<int> type_of = types_in_order(types);
  const int n = static_cast<int>(type_of.size());
  s.grains.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Grain g = make_grain(types, type_of[static_cast<std::size_t>(i)]);
    g.x_d = rng.uniform(-h, h);
    g.y_d = rng.uniform(-h, h);
    g.angle_rad = rng.uniform(-units::kPi, units::kPi);
    s.grains.push_back(g);
  }
}

}  // namespace

State initial_state(const SceneConfig& c) {
  State s;
  s.arena = c.arena();
  const std::vector<GrainType> types = c.grain_types();
  if (!c.grains.empty()) {
    for (std::size_t i = 0; i < c.grains.size(); ++i) {
      const GrainSpec& spec = c.grains[i];
      Grain g = make_grain(types, spec.type);
      g.x_d = spec.x_d, g.y_d = spec.y_d, g.angle_rad = spec.angle_rad;
      g.vx_dps = spec.vx_dps, g.vy_dps = spec.vy_dps, g.omega_radps = spec.omega_radps;
      if (!std::isfinite(g.x_d) || !std::isfinite(g.y_d) || s.arena.distance_inside_d(g.x_d, g.y_d) <= 0)
        throw InputError("grains[" + std::to_string(i) + "]: centre (" + std::to_string(g.x_d) + ", " +
                         std::to_string(g.y_d) + ") lies outside the arena");
      s.grains.push_back(g);
    }
    return s;
  }

  if (c.placement == Placement::Authors) {
    place_like_the_authors(c, types, s);
    return s;
  }
  const std::vector<int> type_of = types_in_order(types);
  const int n = static_cast<int>(type_of.size());
  Rng rng(c.seed);
  // The grid's cell holds the largest pair of bounding circles, so that a blocking grain is
  // always in a neighbouring cell (each type's own circle is tested below).
  double rmax = 0;
  for (const GrainType& t : types) rmax = std::max(rmax, t.shape.circumradius_d());
  const double R = s.arena.circumradius_d;
  PlacementGrid grid(R, 2 * rmax + kPlacementGap_d);
  s.grains.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Grain g = make_grain(types, type_of[static_cast<std::size_t>(i)]);
    const double r = g.shape.circumradius_d();
    bool placed = false;
    for (int attempt = 0; attempt < kPlacementTriesPerGrain && !placed; ++attempt) {
      const double x = rng.uniform(-R, R), y = rng.uniform(-R, R);
      if (s.arena.distance_inside_d(x, y) < r + kPlacementGap_d) continue;
      const bool blocked = grid.any_near(x, y, [&](int k) {
        const Grain& o = s.grains[k];
        const double min = r + o.shape.circumradius_d() + kPlacementGap_d;
        const double dx = x - o.x_d, dy = y - o.y_d;
        return dx * dx + dy * dy < min * min;
      });
      if (blocked) continue;
      g.x_d = x, g.y_d = y;
      placed = true;
    }
    if (!placed) {
      std::ostringstream os;
      os << "scene.n_grains: cannot place " << n << " grains without overlap (packing fraction "
         << c.packing_fraction() << "): grain " << i << " found no free spot in " << kPlacementTriesPerGrain
         << " tries; use fewer grains or a larger arena";
      throw InputError(os.str());
    }
    g.angle_rad = rng.uniform(-units::kPi, units::kPi);
    grid.add(i, g.x_d, g.y_d);
    s.grains.push_back(g);
  }
  return s;
}

}  // namespace mg
