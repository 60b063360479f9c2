#pragma once
// The benchmark's figure (docs/bench/pareto.png): (a) CPU time against the worst
// deterministic probe error, with the Pareto front; (b) CPU time against |d<k_1>| with its
// standard error. Drawn by gnuplot from pareto.dat, both written into the bench folder.

#include <filesystem>
#include <string>
#include <vector>

namespace mg::bench {

struct ParetoPoint {
  std::string name;
  double cpu_s_per_sim_s = 0;  // median CPU seconds per simulated second
  double probe_error = 0;      // largest of |force err|, |contact-time err|, |slide err| (relative)
  double dk1 = 0, dk1_se = 0, dk1_p = 1;  // <k_1> difference from the reference, its se, Welch p
};

// on_front[i] is true when no other point is at least as fast and at least as accurate
// (probe error) while strictly better in one of the two.
std::vector<bool> pareto_front(const std::vector<ParetoPoint>& points);

// Writes pareto.dat and pareto.gp into dir and runs gnuplot; false (with a message on
// stderr) when gnuplot is missing or fails. The PNG appears under its name only when whole.
bool draw_pareto_plot(const std::filesystem::path& dir, const std::vector<ParetoPoint>& points, int seeds);

}  // namespace mg::bench
