#pragma once
// Accuracy probes for the benchmark: small scenes with a known answer, run with the settings
// (dt, iterations, force options, friction model) of a given config.

#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg::bench {

// Relative error of the first-contact time of two unlike disks released 3 d apart, base
// friction off, against the two-body ODE r'' = -2 k mu_1 / (m r^4) (RK4, step 1e-5 s).
double contact_time_error(const SceneConfig& settings);

// Relative error of the sliding distance of a disk started at 2 m/s against v0^2/(2 nu g)
// (for the base-friction model of `settings`).
double sliding_distance_error(const SceneConfig& settings);

// RMS relative error of the magnetic forces with the options of `settings` against the exact
// double all-pairs sum, on the grains of `s`: sqrt(sum |dF|^2 / sum |F|^2).
double magnetic_force_error(const SceneConfig& settings, const State& s);

}  // namespace mg::bench
