#include "physics/simulation.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>

#include "core/clock.hpp"
#include "physics/box2d_timers.hpp"
#include "physics/guard.hpp"
#include "physics/magnetic.hpp"

namespace mg::physics {

std::string stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::KineticEnergy: return "kinetic_energy";
    case StopReason::AtRest: return "at_rest";
    case StopReason::TimeLimit: return "t_max";
    case StopReason::Interrupted: return "interrupted";
    case StopReason::Unstable: return "unstable";
  }
  return "?";
}

namespace {
// A reference that makes the linker take box2d_timers.cpp (Box2D's profile clock reads off).
[[gnu::used]] const bool* const kLinkBox2dTimers = &kBox2dTimersOff;

constexpr std::uintptr_t kWallTag = 0;  // body user data: 0 wall, i + 1 grain i

int grain_of(const b2Fixture* f) {
  return static_cast<int>(const_cast<b2Fixture*>(f)->GetBody()->GetUserData().pointer) - 1;
}

// Box2D mixes the friction of two fixtures as sqrt(f1 f2) and restitution as the maximum;
// this listener sets each new contact's coefficients to the configured values instead: the
// wall's for a grain-wall contact; for two grains of one type that type's, for two types
// Box2D's own mixing of theirs (sqrt(f_a f_b), max(e_a, e_b)).
//
// Restitution belongs to the impact: the step in which two grains start touching. A contact
// that was already touching the step before gets restitution 0. Otherwise a resting contact
// under a dipole load F (approach speed F dt / m per step, 0.05 to 0.2 m/s here, above the
// 0.01 m/s threshold) would bounce every step and the grains would jitter and creep forever.
class ContactMaterials : public b2ContactListener {
 public:
  ContactMaterials(const SceneConfig& c) : c_(c) {}
  // Each grain's type index (0-based), and each type's grain-grain friction and restitution.
  std::vector<int> type_of_grain;
  std::vector<double> friction, restitution;
  void BeginContact(b2Contact* contact) override {
    const int a = grain_of(contact->GetFixtureA()), b = grain_of(contact->GetFixtureB());
    if (a < 0 || b < 0) {
      contact->SetFriction(static_cast<float>(c_.wall_friction));
      contact->SetRestitution(static_cast<float>(c_.wall_restitution));
      return;
    }
    const int ta = type_of_grain[static_cast<std::size_t>(a)], tb = type_of_grain[static_cast<std::size_t>(b)];
    const double fa = friction[static_cast<std::size_t>(ta)], fb = friction[static_cast<std::size_t>(tb)];
    const double ea = restitution[static_cast<std::size_t>(ta)], eb = restitution[static_cast<std::size_t>(tb)];
    contact->SetFriction(static_cast<float>(fa == fb ? fa : std::sqrt(fa * fb)));
    contact->SetRestitution(static_cast<float>(std::max(ea, eb)));
  }
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override {
    if (c_.restitution_at_impact_only && old_manifold->pointCount > 0) contact->SetRestitution(0.0f);
  }

 private:
  const SceneConfig& c_;
};

// One Box2D shape per grain type. Box2D rounds every polygon by a skin of b2_polygonRadius
// (0.01 m): with "shrunk" the polygon's outline is moved 0.01 d inward (a regular polygon is
// scaled about its centre) so that polygon plus skin touches where the true faces are (the
// vertices end rounded, 0.01 d inside the true corners).
struct TypeShape {
  b2CircleShape disk;
  b2PolygonShape polygon;
  bool is_disk = true;
  const b2Shape* shape() const { return is_disk ? static_cast<const b2Shape*>(&disk) : &polygon; }
};

TypeShape box2d_shape(const Shape& s, PolygonSkin skin) {
  TypeShape t;
  t.is_disk = s.is_disk();
  if (s.is_disk()) {
    t.disk.m_radius = static_cast<float>(s.circumradius_d());
    return t;
  }
  std::array<geometry::Vec2, kMaxPolygonVertices> v{};
  if (skin == PolygonSkin::Shrunk) v = geometry::inset_vertices(s, b2_polygonRadius);
  else geometry::world_vertices(s, 0, 0, 0, v);
  b2Vec2 p[kMaxPolygonVertices];
  for (int j = 0; j < s.sides(); ++j)
    p[j].Set(static_cast<float>(v[static_cast<std::size_t>(j)].x),
             static_cast<float>(v[static_cast<std::size_t>(j)].y));
  t.polygon.Set(p, s.sides());
  return t;
}
}  // namespace

struct Simulation::World {
  explicit World(const SceneConfig& c) : world(b2Vec2(0, 0)), materials(c) {}
  b2World world;
  ContactMaterials materials;
  std::vector<b2Body*> bodies;  // one per grain, same order as State::grains
  std::vector<Propulsion> propulsion;  // per type index
};

Simulation::Simulation(const SceneConfig& config, const State& initial)
    : config_(config), world_(std::make_unique<World>(config_)), state_(initial) {
  b2World& w = world_->world;
  w.SetContactListener(&world_->materials);
  w.SetAllowSleeping(sleeping_enabled());
  w.SetContinuousPhysics(config_.bullets);

  // The wall: a static chain loop along the polygon. Box2D 2.4 chains are one-sided and
  // collide on the right of each edge, so the vertices go clockwise to face the inside.
  b2BodyDef ground_def;
  ground_def.userData.pointer = kWallTag;
  b2Body* ground = w.CreateBody(&ground_def);
  std::vector<b2Vec2> verts;
  for (int i = state_.arena.sides; i > 0; --i) {
    const auto v = state_.arena.vertex(i % state_.arena.sides);
    verts.emplace_back(static_cast<float>(v.x), static_cast<float>(v.y));
  }
  b2ChainShape chain;
  chain.CreateLoop(verts.data(), static_cast<int32>(verts.size()));
  b2FixtureDef wall_fd;
  wall_fd.shape = &chain;
  wall_fd.friction = static_cast<float>(config_.wall_friction);
  wall_fd.restitution = static_cast<float>(config_.wall_restitution);
  wall_fd.restitutionThreshold = static_cast<float>(config_.restitution_threshold_mps);
  ground->CreateFixture(&wall_fd);
  // The base the friction joints hold on to: a body of its own, because Box2D never lets two
  // bodies joined by a joint collide, and grains must collide with the wall.
  b2Body* base = w.CreateBody(&ground_def);

  // The grains' types: a grain of a type outside the scene's list (a state read from a file)
  // takes the last type's materials.
  const std::vector<GrainType> types = config_.grain_types();
  for (const GrainType& t : types) {
    world_->materials.friction.push_back(t.friction);
    world_->materials.restitution.push_back(t.restitution);
    world_->propulsion.push_back(t.propulsion);
  }
  auto type_index = [&](const Grain& g) { return std::clamp(g.type, 1, static_cast<int>(types.size())) - 1; };
  // The Box2D shape of each distinct outline (states may carry shapes of their own); a deque
  // keeps the shapes handed out in place.
  std::deque<std::pair<Shape, TypeShape>> shapes;
  auto shape_for = [&](const Shape& s) -> const b2Shape* {
    for (const auto& [k, v] : shapes)
      if (k == s) return v.shape();
    shapes.emplace_back(s, box2d_shape(s, config_.polygon_skin));
    return shapes.back().second.shape();
  };
  for (std::size_t i = 0; i < state_.grains.size(); ++i) {
    const Grain& g = state_.grains[i];
    const int t = type_index(g);
    world_->materials.type_of_grain.push_back(t);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(g.x_d), static_cast<float>(g.y_d));
    bd.angle = static_cast<float>(g.angle_rad);
    bd.linearVelocity.Set(static_cast<float>(g.vx_dps), static_cast<float>(g.vy_dps));
    bd.angularVelocity = static_cast<float>(g.omega_radps);
    bd.bullet = config_.bullets;
    bd.userData.pointer = i + 1;
    b2Body* body = w.CreateBody(&bd);
    b2FixtureDef fd;
    fd.shape = shape_for(g.shape);
    fd.density = static_cast<float>(g.density_kgpm2);
    fd.friction = static_cast<float>(types[static_cast<std::size_t>(t)].friction);
    fd.restitution = static_cast<float>(types[static_cast<std::size_t>(t)].restitution);
    fd.restitutionThreshold = static_cast<float>(config_.restitution_threshold_mps);
    body->CreateFixture(&fd);
    if (g.shape.is_polygon() && config_.polygon_skin == PolygonSkin::Shrunk) {
      // A shrunk polygon keeps the true polygon's mass and moment of inertia (Box2D's polygon
      // mass ignores the skin, so it would otherwise be lighter: 5% for the triangle).
      b2MassData true_mass;
      true_mass.mass = static_cast<float>(g.mass_kg());
      true_mass.center.SetZero();
      true_mass.I = static_cast<float>(g.mass_kg() * g.shape.inertia_per_mass_d2());
      body->SetMassData(&true_mass);
    }
    world_->bodies.push_back(body);
    if (g.mu != 0 && config_.magnetic_prefactor != 0) dipole_grains_.push_back(static_cast<int>(i));
  }
  if (dipole_grains_.size() < 2) dipole_grains_.clear();  // one dipole alone feels no force

  settle();

  const double nu = config_.base_friction_coefficient;
  if (config_.base_friction == BaseFriction::Coulomb && nu > 0) {
    for (std::size_t i = 0; i < world_->bodies.size(); ++i) {
      b2Body* body = world_->bodies[i];
      const Grain& g = state_.grains[i];
      // Coulomb friction with the base: a velocity constraint to the static ground whose
      // force is capped at nu m g and torque at nu m g <|r|> (docs/model.md).
      const double weight_N = g.mass_kg() * config_.gravity_mps2;
      b2FrictionJointDef jd;
      jd.Initialize(base, body, body->GetWorldCenter());
      jd.maxForce = static_cast<float>(nu * weight_N);
      jd.maxTorque = static_cast<float>(nu * weight_N * g.shape.mean_radius_d());
      w.CreateJoint(&jd);
    }
  }
  rest_fx_.assign(state_.grains.size(), std::numeric_limits<double>::quiet_NaN());
  rest_fy_ = rest_fx_;
  kinetic_energy_J_ = mg::kinetic_energy_J(state_);
}

Simulation::~Simulation() = default;

void Simulation::settle() {
  if (config_.settle_steps == 0) return;
  // Before t = 0 and before the friction joints exist: contacts alone push overlaps apart.
  for (int k = 0; k < config_.settle_steps; ++k)
    world_->world.Step(static_cast<float>(config_.dt_s), config_.velocity_iterations, config_.position_iterations);
  read_back(/*advance_clock=*/false);
  if (!instability_.empty()) instability_ = "while settling: " + instability_;
}

bool Simulation::sleeping_enabled() const {
  return config_.sleep && config_.base_friction == BaseFriction::Coulomb;
}

bool Simulation::propelled() const { return state_.time_s < config_.t_off_s; }

int Simulation::awake_count() const {
  int n = 0;
  for (const b2Body* b : world_->bodies) n += b->IsAwake();
  return n;
}

void Simulation::apply_magnetic_forces() {
  if (dipole_grains_.empty()) return;
  const std::size_t n = dipole_grains_.size();
  mx_.resize(n), my_.resize(n), mmu_.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    const Grain& g = state_.grains[dipole_grains_[a]];
    mx_[a] = g.x_d, my_[a] = g.y_d, mmu_[a] = g.mu;
  }
  MagneticOptions opt{config_.magnetic_prefactor * config_.weight_N(), config_.magnetic_cutoff_d, config_.cell_list,
                      config_.force_precision};
  magnetic_forces(opt, mx_, my_, mmu_, mfx_, mfy_);
  const double wake_change_N = kWakeForceChange * config_.base_friction_coefficient * config_.weight_N();
  for (std::size_t a = 0; a < n; ++a) {
    const int i = dipole_grains_[a];
    b2Body* b = world_->bodies[i];
    if (!b->IsAwake()) {
      // Asleep: Coulomb friction holds it against this force. Keep it asleep while the force
      // stays what it was when it fell asleep.
      if (std::isnan(rest_fx_[i])) {
        rest_fx_[i] = mfx_[a], rest_fy_[i] = mfy_[a];
        continue;
      }
      if (std::hypot(mfx_[a] - rest_fx_[i], mfy_[a] - rest_fy_[i]) <= wake_change_N) continue;
      b->SetAwake(true);
    }
    rest_fx_[i] = std::numeric_limits<double>::quiet_NaN();
    b->ApplyForceToCenter(b2Vec2(static_cast<float>(mfx_[a]), static_cast<float>(mfy_[a])), false);
  }
}

void Simulation::apply_seed_friction() {
  // The authors' base friction (docs/model.md): above a velocity threshold an opposing force
  // nu m g and spin damping 0.95 per step; below it the grain is stopped outright. It reads
  // the velocities after this step's impulse, as the authors' program does.
  const double nu = config_.base_friction_coefficient;
  const double threshold_mps = nu * config_.gravity_mps2 * config_.dt_s;
  for (std::size_t i = 0; i < world_->bodies.size(); ++i) {
    b2Body* b = world_->bodies[i];
    const double f_N = nu * (state_.grains[i].mass_kg() * config_.gravity_mps2);  // nu m g
    const b2Vec2 v = b->GetLinearVelocity();
    const double speed = v.Length();
    if (speed > threshold_mps) {
      b->ApplyForceToCenter(b2Vec2(static_cast<float>(-f_N * v.x / speed), static_cast<float>(-f_N * v.y / speed)), true);
      b->SetAngularVelocity(0.95f * b->GetAngularVelocity());
    } else {
      b->SetLinearVelocity(b2Vec2(0, 0));
      b->SetAngularVelocity(0);
    }
  }
}

void Simulation::apply_propulsion() {
  if (!propelled() || state_.step % config_.period_steps != 0 || config_.impulse_force_fw == 0) return;
  const double j_Ns = config_.impulse_force_fw * config_.weight_N() * config_.dt_s;
  for (std::size_t i = 0; i < world_->bodies.size(); ++i) {
    b2Body* b = world_->bodies[i];
    const Grain& g = state_.grains[i];
    const double angle = config_.frame == PropulsionFrame::Body ? g.angle_rad : config_.lab_direction_rad;
    const Propulsion p = world_->propulsion[static_cast<std::size_t>(world_->materials.type_of_grain[i])];
    if (p == Propulsion::Off) continue;
    const double s = p == Propulsion::Backward ? -j_Ns : j_Ns;
    b->ApplyLinearImpulseToCenter(b2Vec2(static_cast<float>(s * std::cos(angle)), static_cast<float>(s * std::sin(angle))), true);
  }
}

void Simulation::read_back(bool advance_clock) {
  State& next = next_state_;
  next = state_;  // reuses next_state_'s storage: no allocation per step
  for (std::size_t i = 0; i < world_->bodies.size(); ++i) {
    const b2Body* b = world_->bodies[i];
    Grain& g = next.grains[i];
    const b2Vec2 p = b->GetPosition(), v = b->GetLinearVelocity();
    g.x_d = p.x, g.y_d = p.y, g.angle_rad = b->GetAngle();
    g.vx_dps = v.x, g.vy_dps = v.y, g.omega_radps = b->GetAngularVelocity();
  }
  instability_ = guard_message(next, state_.step + (advance_clock ? 1 : 0));
  if (!instability_.empty()) return;
  if (advance_clock) {
    next.time_s = (state_.step + 1) * config_.dt_s;
    next.step = state_.step + 1;
  }
  std::swap(state_, next);
  kinetic_energy_J_ = mg::kinetic_energy_J(state_);
}

void Simulation::step() {
  if (!instability_.empty()) return;
  // The authors' order: the impulse, then the magnetic and base-friction forces from the
  // velocities it left, then the Box2D step.
  auto t0 = WallClock::now();
  apply_propulsion();
  auto t1 = WallClock::now();
  apply_magnetic_forces();
  auto t2 = WallClock::now();
  timings_.magnetic_s += seconds_between(t1, t2);
  if (config_.base_friction == BaseFriction::Seed) apply_seed_friction();
  timings_.propulsion_friction_s += seconds_between(t0, t1) + seconds_since(t2);
  t2 = WallClock::now();
  world_->world.Step(static_cast<float>(config_.dt_s), config_.velocity_iterations, config_.position_iterations);
  auto t3 = WallClock::now();
  timings_.box2d_s += seconds_between(t2, t3);
  read_back();
  timings_.readback_s += seconds_since(t3);
}

StopReason Simulation::stop_reason() const {
  if (!instability_.empty()) return StopReason::Unstable;
  const double t = state_.time_s;
  if (t >= config_.t_max_s) return StopReason::TimeLimit;
  if (propelled()) return StopReason::None;
  // Every grain asleep: nothing moves and the forces on each grain are those it sleeps
  // under, so no later step can change the state.
  if (sleeping_enabled() && awake_count() == 0) return StopReason::AtRest;
  if (t < config_.min_time_s) return StopReason::None;
  if (state_.step % config_.check_every_steps != 0) return StopReason::None;
  if (kinetic_energy_J_ < config_.ke_threshold_fwd * config_.weight_N() * units::kD_m) return StopReason::KineticEnergy;
  return StopReason::None;
}

std::vector<std::pair<int, int>> Simulation::touching_pairs() const {
  std::vector<std::pair<int, int>> pairs;
  for (const b2Contact* c = world_->world.GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    int a = grain_of(c->GetFixtureA()), b = grain_of(c->GetFixtureB());
    if (a < 0 || b < 0) continue;
    if (a > b) std::swap(a, b);
    pairs.emplace_back(a, b);
  }
  return pairs;
}

}  // namespace mg::physics
