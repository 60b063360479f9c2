// magrains.Simulation: a scene stepped under the caller's control, for custom stopping rules
// and live plots. It is the physics::Simulation that run::run_scene drives: stepped until its
// own stop rule fires, it reaches the state run() returns, bit for bit.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>

#include "physics/simulation.hpp"
#include "python/bindings.hpp"
#include "python/interruptible.hpp"
#include "scene/placement.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mg::python {
namespace {

class SteppedSimulation {
 public:
  explicit SteppedSimulation(const SceneConfig& config)
      : initial_(mg::initial_state(config)), sim_(std::make_unique<physics::Simulation>(config, initial_)) {}

  // Up to `n` steps, fewer when the scene's stop rule says stop; the steps taken. The GIL is
  // released in slices of kSlice, between which Ctrl-C raises KeyboardInterrupt (the steps
  // taken so far stay taken).
  std::int64_t step(std::int64_t n) {
    std::int64_t taken = 0;
    for (;;) {
      bool stopped = false;
      {
        py::gil_scoped_release release;
        std::lock_guard lock(mutex_);
        const auto t0 = std::chrono::steady_clock::now();
        while (taken < n && !(stopped = sim_->stop_reason() != physics::StopReason::None) &&
               std::chrono::steady_clock::now() - t0 < kSlice) {
          sim_->step();
          ++taken;
        }
      }
      if (stopped || taken >= n) return taken;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }
  // Steps until the scene's stop rule fires; the stop reason.
  std::string run() {
    while (!stop_reason()) step(std::numeric_limits<std::int64_t>::max());
    return *stop_reason();
  }

  State state() const { return locked([&] { return sim_->state(); }); }
  const State& initial_state() const { return initial_; }
  const SceneConfig& config() const { return sim_->config(); }
  std::optional<std::string> stop_reason() const {
    const physics::StopReason r = locked([&] { return sim_->stop_reason(); });
    if (r == physics::StopReason::None) return std::nullopt;
    return physics::stop_reason_name(r);
  }
  double time_s() const { return locked([&] { return sim_->state().time_s; }); }
  std::int64_t steps() const { return locked([&] { return sim_->state().step; }); }
  double kinetic_energy_J() const { return locked([&] { return sim_->kinetic_energy_J(); }); }
  bool propelled() const { return locked([&] { return sim_->propelled(); }); }
  int awake() const { return locked([&] { return sim_->awake_count(); }); }
  std::string instability() const { return locked([&] { return sim_->instability(); }); }

 private:
  template <class F>
  std::invoke_result_t<F> locked(F f) const {
    std::lock_guard lock(mutex_);
    return f();
  }
  State initial_;
  std::unique_ptr<physics::Simulation> sim_;
  mutable std::mutex mutex_;  // stepping (GIL released) against reads from other Python threads
};

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<SteppedSimulation>(m, "Simulation", "A scene stepped under control: step(n), the state between steps")
      .def(py::init<const SceneConfig&>(), "config"_a)
      .def("step", &SteppedSimulation::step, "n"_a = 1,
           "Takes up to n steps of physics.dt_s, fewer when the scene's stop rule fires; returns the steps taken")
      .def("run", &SteppedSimulation::run, "Steps until the scene's stop rule fires; returns the stop reason")
      .def_property_readonly("state", &SteppedSimulation::state, "The state now (a copy)")
      .def_property_readonly("initial_state", &SteppedSimulation::initial_state)
      .def_property_readonly("config", &SteppedSimulation::config)
      .def_property_readonly("time_s", &SteppedSimulation::time_s, "Simulated time, in s")
      .def_property_readonly("steps", &SteppedSimulation::steps, "Steps taken")
      .def_property_readonly("kinetic_energy_J", &SteppedSimulation::kinetic_energy_J,
                             "Kinetic energy of all grains, in J (F_w d = 7.705 J)")
      .def_property_readonly("propelled", &SteppedSimulation::propelled, "Whether t < propulsion.t_off_s")
      .def_property_readonly("awake", &SteppedSimulation::awake, "Grains not asleep")
      .def_property_readonly("stop_reason", &SteppedSimulation::stop_reason,
                             "None while the scene's stop rule says go on; else kinetic_energy, at_rest, t_max or unstable")
      .def_property_readonly("instability", &SteppedSimulation::instability,
                             "What went wrong when stop_reason is unstable (the state is the last good one)");
}

}  // namespace mg::python
