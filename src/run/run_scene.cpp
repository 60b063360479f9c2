#include "run/run_scene.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "analysis/analysis_json.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/fnv_hash.hpp"
#include "core/progress.hpp"
#include "io/xyz.hpp"
#include "scene/placement.hpp"

namespace mg::run {
namespace {

// Streams trajectory frames to a temporary file (TemporaryFile: created exclusively), renamed
// into place when the run ends. A failed write (a full disk) stops the run at once with the
// system's reason, and the temporary file is removed.
class TrajectoryWriter {
 public:
  TrajectoryWriter(const std::filesystem::path& path, int every) : every_(every) {
    if (path.empty() || every <= 0) return;
    ensure_directory(path.parent_path().empty() ? "." : path.parent_path());
    tmp_.emplace(path);
  }
  void maybe_write(const State& s) {
    if (!tmp_ || s.step % every_ != 0) return;
    std::ostringstream frame;
    io::write_xyz_frame(frame, s);
    tmp_->write(frame.str());
    hash_.update(frame.str());
  }
  // Renames the file into place; its path and content hash go into `r` (the manifest).
  void close(RunResult& r) {
    if (!tmp_) return;
    tmp_->commit();
    r.trajectory_path = tmp_->target();
    r.trajectory_hash = hash_.hex();
    tmp_.reset();
  }

 private:
  int every_;
  std::optional<TemporaryFile> tmp_;
  Fnv1a hash_;
};

}  // namespace

RunResult run_scene(const SceneConfig& config, const RunOptions& options) {
  RunResult r;
  r.config = config;
  r.initial_state = initial_state(config);
  physics::Simulation sim(config, r.initial_state);
  TrajectoryWriter trajectory(options.trajectory_path, config.trajectory_every_steps);
  trajectory.maybe_write(sim.state());

  SeriesRecorder series(options.record_series ? config.series_every_steps : 0);
  Progress progress(options.label, "steps", options.progress);
  const double fw_d = config.weight_N() * units::kD_m;
  const double t_expect = std::max(config.t_off_s, config.min_time_s);
  r.outcome = physics::run_until_stop(
      sim,
      [&](const physics::Simulation& s) {
        trajectory.maybe_write(s.state());
        series.sample(s);
        if (options.on_step) options.on_step(s);
        if (options.progress && s.state().step % 100 == 0) {
          char buf[128];
          std::snprintf(buf, sizeof buf, "t %.2f s, %s, KE %.3g F_w d, %d awake", s.state().time_s,
                        s.propelled() ? "propelled" : "relaxing", s.kinetic_energy_J() / fw_d, s.awake_count());
          // Until t_off the length of the run is known; after, the energy decides.
          progress.update(static_cast<double>(s.state().step),
                          s.propelled() ? t_expect / config.dt_s : 0.0, buf);
        }
      },
      options.interrupt);
  trajectory.close(r);
  r.final_state = sim.state();
  r.timings = sim.timings();
  r.final_kinetic_energy_J = sim.kinetic_energy_J();
  r.analysis = analysis::analyse(r.final_state);
  series.finish(r.initial_state, r.final_state, r.final_kinetic_energy_J);
  r.series = series.rows();

  // Box2D's touching contacts against the geometric graph (docs/analysis.md).
  auto box2d = analysis::graph_from_edges(static_cast<int>(r.final_state.grains.size()), sim.touching_pairs());
  r.box2d_edges = static_cast<int>(box2d.edges.size());
  const auto& geo = r.analysis.graph.edges;
  std::vector<std::pair<int, int>> diff;
  std::set_difference(box2d.edges.begin(), box2d.edges.end(), geo.begin(), geo.end(), std::back_inserter(diff));
  r.box2d_edges_not_geometric = static_cast<int>(diff.size());
  diff.clear();
  std::set_difference(geo.begin(), geo.end(), box2d.edges.begin(), box2d.edges.end(), std::back_inserter(diff));
  r.geometric_edges_not_box2d = static_cast<int>(diff.size());

  char buf[160];
  std::snprintf(buf, sizeof buf, "%s at t = %.2f s (%lld steps), <k_1> = %.3f, %d clusters",
                physics::stop_reason_name(r.outcome.reason).c_str(), r.final_state.time_s,
                static_cast<long long>(r.final_state.step), r.analysis.mean_degree_type1, r.analysis.cluster_count);
  progress.finish(buf);
  return r;
}

std::string summary_json(const RunResult& r) {
  nlohmann::ordered_json j;
  j["magrains_version"] = MAGRAINS_VERSION;
  j["schema_version"] = kSummarySchemaVersion;
  // With [[types]] the paper's mixture, mix_ratio and dipole_ratio mean nothing: "types".
  j["mixture"] = r.config.types.empty() ? r.config.mixture : std::string("types");
  j["mix_ratio"] = r.config.mix_ratio;
  j["dipole_ratio"] = r.config.dipole_ratio;
  j["seed"] = r.config.seed;
  j["base_friction"] = std::string(base_friction_name(r.config.base_friction));
  j["n_grains"] = r.final_state.grains.size();
  j["n_type1"] = r.config.n_type1();
  j["packing_fraction"] = r.config.packing_fraction();
  nlohmann::ordered_json types = nlohmann::ordered_json::array();
  int t = 0;
  for (const GrainType& g : r.config.grain_types()) {
    types.push_back({{"type", ++t},
                     {"name", g.name},
                     {"shape", shape_name(g.shape)},
                     {"count", g.count},
                     {"equal_area_diameter_d", g.shape.equal_area_diameter_d()},
                     {"circumradius_d", g.shape.circumradius_d()},
                     {"moment", g.moment},
                     {"propulsion", std::string(propulsion_name(g.propulsion))}});
  }
  j["types"] = types;
  j["steps"] = r.final_state.step;
  j["simulated_time_s"] = r.final_state.time_s;
  j["stop_reason"] = physics::stop_reason_name(r.outcome.reason);
  if (!r.outcome.message.empty()) j["instability"] = r.outcome.message;
  j["final_kinetic_energy_J"] = r.final_kinetic_energy_J;
  j["final_kinetic_energy_fwd"] = r.final_kinetic_energy_J / (r.config.weight_N() * units::kD_m);
  j["wall_seconds"] = r.outcome.wall_s;
  j["cpu_seconds"] = r.outcome.cpu_s;
  j["steps_per_second"] = r.outcome.wall_s > 0 ? r.final_state.step / r.outcome.wall_s : 0.0;
  j["timings_s"] = {{"box2d_step", r.timings.box2d_s},
                    {"magnetic", r.timings.magnetic_s},
                    {"propulsion_friction", r.timings.propulsion_friction_s},
                    {"readback", r.timings.readback_s}};
  j["contacts"] = {{"box2d_touching_edges", r.box2d_edges},
                   {"box2d_not_geometric", r.box2d_edges_not_geometric},
                   {"geometric_not_box2d", r.geometric_edges_not_box2d}};
  j["analysis"] = analysis::to_json(r.analysis);
  return j.dump(2) + "\n";
}

}  // namespace mg::run
