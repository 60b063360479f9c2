#pragma once
// One scene advancing in time on Box2D. Box2D stays behind this class: callers see
// SceneConfig in, State and contact pairs out.
//
// Before t = 0: scene.settle_steps Box2D steps with contacts only (no magnetic force, no
// impulse, no base friction) push overlapping grains apart.
// Each step (dt), in the order of the authors' program:
//  1. a propulsion impulse F_imp dt per grain every P steps while t < t_off;
//  2. magnetic forces on every grain with a dipole (exact all-pairs sum by default);
//  3. base friction: the seed model's explicit force and spin damping from the velocities
//     after the impulse (the coulomb model is a b2FrictionJoint per grain, solved inside
//     the Box2D step);
//  4. the Box2D step; the new state is read back and checked (NaN, Inf, outside the arena).

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg::physics {

enum class StopReason { None, KineticEnergy, AtRest, TimeLimit, Interrupted, Unstable };
std::string stop_reason_name(StopReason r);  // "kinetic_energy", "at_rest", "t_max", ...

// Wall seconds spent in each part of the step, summed over all steps.
struct StepTimings {
  double box2d_s = 0;              // b2World::Step
  double magnetic_s = 0;           // dipole force sum and its application
  double propulsion_friction_s = 0;  // impulses, seed friction, sleeping bookkeeping
  double readback_s = 0;           // reading and checking the new state
};

// A sleeping grain is woken when the magnetic force on it has changed by more than this
// fraction of its friction cap nu m g since it fell asleep.
inline constexpr double kWakeForceChange = 0.01;

class Simulation {
 public:
  Simulation(const SceneConfig& config, const State& initial);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void step();
  // Why the run should stop now, or StopReason::None to go on.
  StopReason stop_reason() const;
  // Set after a step that produced a NaN, an Inf or a grain outside the arena: names the
  // step and the grain. state() then still returns the last good state.
  const std::string& instability() const { return instability_; }

  const State& state() const { return state_; }  // the last good state
  // Pairs of grains (i < j) whose Box2D contact is touching, walls excluded.
  std::vector<std::pair<int, int>> touching_pairs() const;
  double kinetic_energy_J() const { return kinetic_energy_J_; }
  bool propelled() const;  // t < t_off
  int awake_count() const;
  const StepTimings& timings() const { return timings_; }
  const SceneConfig& config() const { return config_; }
  bool sleeping_enabled() const;  // sleep = true and a model that holds grains at rest

 private:
  struct World;
  void apply_magnetic_forces();
  void apply_seed_friction();
  void apply_propulsion();
  void settle();
  // Reads the bodies into state_ after a check; advance_clock adds one step of dt.
  void read_back(bool advance_clock = true);

  SceneConfig config_;
  std::unique_ptr<World> world_;
  State state_;
  State next_state_;  // read_back's scratch
  double kinetic_energy_J_ = 0;
  std::string instability_;
  StepTimings timings_;
  // Grains with a dipole: indices and flat arrays for the force sum.
  std::vector<int> dipole_grains_;
  std::vector<double> mx_, my_, mmu_, mfx_, mfy_;
  // Magnetic force on each sleeping grain when it fell asleep (NaN while awake).
  std::vector<double> rest_fx_, rest_fy_;
};

}  // namespace mg::physics
