#pragma once
// One scene from config to analysed final state, and the run folder that records it.
// Every command that simulates (run, render, panel, movie, sweep, check) goes through here.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "analysis/analysis.hpp"
#include "physics/runner.hpp"
#include "run/time_series.hpp"
#include "scene/config.hpp"

namespace mg::run {

struct RunOptions {
  bool progress = true;                  // progress line on stderr
  std::string label = "run";             // starts the progress line
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const physics::Simulation&)> on_step;  // after every step
  std::filesystem::path trajectory_path;  // non-empty with output.trajectory_every_steps > 0
  bool record_series = false;            // measure the run every output.series_every_steps steps
};

struct RunResult {
  SceneConfig config;
  State initial_state, final_state;
  analysis::Analysis analysis;           // of the final state, geometric contacts
  physics::RunOutcome outcome;
  physics::StepTimings timings;
  double final_kinetic_energy_J = 0;
  int box2d_edges = 0;                   // touching Box2D contacts between grains at the end
  int box2d_edges_not_geometric = 0;     // of those, edges the geometric graph lacks
  int geometric_edges_not_box2d = 0;     // and the other way round
  // With RunOptions::record_series and output.series_every_steps > 0: the run over time,
  // from the initial to the final state (time_series.hpp); write_run_folder writes it as
  // series.csv. Empty otherwise.
  std::vector<SeriesRow> series;
  // The trajectory this run streamed (RunOptions::trajectory_path) and the FNV-1a hash of
  // its content, for the folder's manifest; empty when it wrote none.
  std::filesystem::path trajectory_path;
  std::string trajectory_hash;
};

RunResult run_scene(const SceneConfig& config, const RunOptions& options = {});

// summary.json's layout (docs/schemas/summary.schema.json): 2 added schema_version, types and
// the per-type analysis (n_by_type, mean_degree_by_type, contact_matrix); files without
// schema_version are version 1.
inline constexpr int kSummarySchemaVersion = 2;

// The summary as JSON (every figure of the analysis, steps, time, stop reason, energies,
// timings, wall seconds); run_folder.hpp adds the manifest of the folder's files.
std::string summary_json(const RunResult& r);

}  // namespace mg::run
