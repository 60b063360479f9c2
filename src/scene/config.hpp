#pragma once
// A scene: everything that determines a run, read from TOML and validated strictly.
// Every field's comment gives its unit and its TOML key. The member initialisers are the scene
// defaults; configs/default.toml, the default scene, restates every one of them with its
// meaning, and tests/unit/scene_defaults_test.cpp checks that the two agree key by key.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/state.hpp"

namespace mg {

// The four mixtures (type-1 shape, type-2 shape; D disk, T triangle), in the paper's order.
inline constexpr std::array<std::string_view, 4> kMixtures = {"DD", "TT", "DT", "TD"};

enum class BaseFriction { Coulomb, Seed, None };
enum class ForcePrecision { Double, Float };
enum class PropulsionFrame { Body, Lab };
enum class Placement { Clean, Authors };
enum class PolygonSkin { Box2D, Shrunk };

std::string_view base_friction_name(BaseFriction m);
std::string_view force_precision_name(ForcePrecision p);
std::string_view propulsion_frame_name(PropulsionFrame f);
std::string_view placement_name(Placement p);

// A grain type's self-propulsion: along its body +x axis, along -x, or none.
enum class Propulsion { Forward, Backward, Off };
std::string_view propulsion_name(Propulsion p);  // "on", "backward", "off"

// At most this many grain types: one colour each from a colour-blind-safe set (render).
inline constexpr int kMaxGrainTypes = 8;

// One [[types]] table as written (docs/model.md "Grain types"); keys types[i].<member>.
struct TypeSpec {
  std::string name;            // name: a display name (default "type <i+1>")
  int count = 0;               // count: grains of this type (0 with fraction, or with [[grains]])
  double fraction = 0;         // fraction: of N (0 when count is given)
  int sides = 0;               // shape = "disk" (0) / a regular polygon's name, or sides = 3..8
  std::vector<geometry::Vec2> vertices;  // vertices = [[x, y], ...]: a convex polygon, in d
  double diameter_d = 0;       // diameter_d: equal-area diameter (disks and regular polygons: 1 by default)
  double circumradius_d = 0;   // circumradius_d: the size as a circumradius instead (0: not given)
  double density_kgpm2 = 1;    // density_kgpm2: areal density
  double friction = 0.5;       // friction: grain-grain (default physics.grain_friction)
  double restitution = 0.1;    // restitution: grain-grain (default physics.grain_restitution)
  double moment = 1;           // moment: signed vertical dipole, in units of mu_2
  Propulsion propulsion = Propulsion::Forward;  // propulsion: "on", "backward" or "off"
  bool operator==(const TypeSpec&) const = default;
};

// A resolved grain type: from [[types]], or the paper's two from scene.mixture and its keys.
struct GrainType {
  std::string name;
  int count = 0;
  Shape shape;
  double density_kgpm2 = 1;
  double friction = 0.5, restitution = 0.1;
  double moment = 1;  // signed, in units of mu_2
  Propulsion propulsion = Propulsion::Forward;
  double mass_kg() const { return density_kgpm2 * shape.area_d2(); }
};

// The outline a [[types]] table describes (its shape or sides or vertices, and its size).
Shape shape_of(const TypeSpec& t);

// An explicitly listed grain ([[grains]] in TOML).
struct GrainSpec {
  int type = 1;
  double x_d = 0, y_d = 0, angle_rad = 0;
  double vx_dps = 0, vy_dps = 0, omega_radps = 0;
  bool operator==(const GrainSpec&) const = default;
};

struct SceneConfig {
  // [scene]
  std::string mixture = "DD";   // scene.mixture: type-1 shape then type-2 shape, D or T
  int n_grains = 300;           // scene.n_grains (with [[grains]]: their count; a different value is refused)
  double mix_ratio = 1.0;       // scene.mix_ratio: phi_1/phi_2 = N_1/N_2
  double dipole_ratio = 1.0;    // scene.dipole_ratio: mu_1/mu_2 (mu_2 = 1); 0 turns dipoles off
  double dipole_type2 = 1.0;    // scene.dipole_type2: |mu_2| in units of mu_2 (0 turns it off)
  std::uint64_t seed = 1;       // scene.seed: random placement and angles
  int arena_sides = 40;         // scene.arena_sides
  double arena_diameter_d = 45; // scene.arena_diameter_d: diameter of the circumscribed circle
  Placement placement = Placement::Clean;  // scene.placement: "clean" (no overlaps, whole arena) or
                                           // "authors" (their square start, overlaps allowed)
  int settle_steps = 0;         // scene.settle_steps: Box2D steps before t = 0 with no magnetic force,
                                // no impulse and no base friction, to push overlaps apart (authors: 10)
  std::vector<GrainSpec> grains;  // [[grains]]: explicit grains instead of random placement
  double target_packing_fraction = 0;  // scene.packing_fraction: N = round(phi A / sum f_i a_i) (0: not given)
  std::vector<TypeSpec> types;  // [[types]]: the grain types (empty: the paper's two, from the keys above)

  // [physics]
  double dt_s = 0.001;              // physics.dt_s: time step
  double gravity_mps2 = 9.81;       // physics.gravity_mps2: g in F_w = m g and in nu m g (authors: 9.8)
  int velocity_iterations = 4;      // physics.velocity_iterations (Box2D; docs/speed-vs-error.md)
  int position_iterations = 2;      // physics.position_iterations (Box2D)
  BaseFriction base_friction = BaseFriction::Coulomb;  // physics.base_friction
  double base_friction_coefficient = 0.5;  // physics.base_friction_coefficient: nu (static = dynamic)
  double grain_friction = 0.5;      // physics.grain_friction
  double grain_restitution = 0.1;   // physics.grain_restitution
  double wall_friction = 0.5;       // physics.wall_friction
  double wall_restitution = 0.1;    // physics.wall_restitution
  double restitution_threshold_mps = 0.01;  // physics.restitution_threshold_mps (Box2D's default 1 m/s)
  bool restitution_at_impact_only = true;   // physics.restitution_at_impact_only: a contact touching
                                            // since the step before gets none (Box2D, authors: false)
  double magnetic_prefactor = 1.62; // physics.magnetic_prefactor: F = k F_w mu_a mu_b r/|r|^5 (r in d)
  double magnetic_cutoff_d = 0;     // physics.magnetic_cutoff_d: 0 = exact all pairs
  bool cell_list = false;           // physics.cell_list: cell list for the cut-off force
  ForcePrecision force_precision = ForcePrecision::Double;  // physics.force_precision
  bool sleep = true;                // physics.sleep: grains held at rest are not stepped
  bool bullets = false;             // physics.bullets: continuous collision for every grain
  PolygonSkin polygon_skin = PolygonSkin::Box2D;  // physics.polygon_skin: "box2d" (Box2D's 0.01 m skin
                                    // around each triangle) or "shrunk" (the skinned outline is the triangle)

  // [propulsion]
  double impulse_force_fw = 5.41;   // propulsion.impulse_force_fw: F_imp in F_w; impulse = F_imp dt
  int period_steps = 5;             // propulsion.period_steps: P, one impulse every P steps (docs/reproduction.md)
  double t_off_s = 10.0;            // propulsion.t_off_s: impulses stop after this time
  bool reverse_type1 = false;       // propulsion.reverse_type1: push type 1 along body -x
  bool reverse_type2 = false;       // propulsion.reverse_type2
  PropulsionFrame frame = PropulsionFrame::Body;  // propulsion.frame: body axis or a fixed lab direction
  double lab_direction_rad = 0;     // propulsion.lab_direction_rad: direction when frame = "lab"

  // [stop]
  double ke_threshold_fwd = 0.135;  // stop.ke_threshold_fwd: kinetic energy in F_w d
  double t_max_s = 1000;            // stop.t_max_s
  double min_time_s = 0;            // stop.min_time_s: no energy test before this (authors: 100 s)
  int check_every_steps = 1;        // stop.check_every_steps: the energy test runs every K steps (authors: 50)

  // [output]
  int trajectory_every_steps = 0;   // output.trajectory_every_steps: 0 = no trajectory.xyz
  int series_every_steps = 100;     // output.series_every_steps: a series.csv row every K steps
                                    // (100 = 0.1 s at dt = 1 ms); 0 = no series.csv

  // Derived quantities.
  // The grain types, type t at index t - 1; grains 0..N_1-1 are type 1, the next N_2 type 2, ...
  // Without [[types]]: two, from scene.mixture, mix_ratio, dipole_ratio, dipole_type2,
  // propulsion.reverse_type1/2 and physics.grain_friction/restitution. Counts come from the
  // [[grains]] when they are listed.
  std::vector<GrainType> grain_types() const;
  int type_count() const { return types.empty() ? 2 : static_cast<int>(types.size()); }
  Shape shape_of_type(int type) const;
  double signed_dipole_of_type(int type) const;  // the type's moment: +mu_1/mu_2 for type 1, -dipole_type2 for type 2
  int n_type1() const;  // N_1 = round(N r / (1 + r)) for random placement; counted when explicit
  int total_grains() const { return grains.empty() ? n_grains : static_cast<int>(grains.size()); }
  Arena arena() const;
  double weight_N() const;  // F_w = m g with this scene's g
  double packing_fraction() const;  // sum N_i a_i / A
  bool has_dipoles() const;
  bool operator==(const SceneConfig&) const = default;
};

// Parses and validates TOML text. `source` names it in messages (a file path, or "default").
// `overrides` are "key.path=value" strings (from --set), applied before validation.
// Throws InputError: "<source>:<line>: <key>: <what is wrong>".
SceneConfig parse_config(std::string_view text, const std::string& source,
                         const std::vector<std::string>& overrides = {});
SceneConfig load_config_file(const std::string& path, const std::vector<std::string>& overrides = {});

// An override and where it came from, for messages: "" means "--set KEY"; a sweep or panel
// file names its own line ("sweep.toml:4") so the user is not blamed for a --set never typed.
struct Override {
  std::string assignment;  // "section.key=value" (TOML value, or a bare word for a string)
  std::string origin;
};
SceneConfig parse_config_located(std::string_view text, const std::string& source,
                                 const std::vector<Override>& overrides);
SceneConfig load_config_located(const std::string& path, const std::vector<Override>& overrides);
// The default scene, embedded from configs/default.toml.
SceneConfig default_config(const std::vector<std::string>& overrides = {});

// The fully resolved scene as TOML: parse_config(to_toml(c)) reproduces c exactly.
std::string to_toml(const SceneConfig& c);

}  // namespace mg
