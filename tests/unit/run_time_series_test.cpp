// The time series of a run (run/time_series.hpp): a row at t = 0, every K steps, and at
// the final state; each row holds the figures the analysis gives for that state (exact),
// and series.csv has one line per row under its header.
#include <gtest/gtest.h>

#include <sstream>

#include "analysis/analysis.hpp"
#include "run/run_scene.hpp"
#include "run/time_series.hpp"
#include "scene/config.hpp"

namespace mg::run {
namespace {

TEST(RunTimeSeries, RowsEveryKStepsFromStartToFinishMatchTheAnalysis) {
  const SceneConfig config = default_config({"scene.n_grains=40", "propulsion.t_off_s=0.3", "stop.t_max_s=0.55"});
  SeriesRecorder series(100);
  RunOptions o;
  o.progress = false;
  std::vector<State> sampled;
  o.on_step = [&](const physics::Simulation& sim) {
    series.sample(sim);
    if (sim.state().step % 100 == 0) sampled.push_back(sim.state());
  };
  const RunResult r = run_scene(config, o);
  series.finish(r.initial_state, r.final_state, r.final_kinetic_energy_J);
  const auto& rows = series.rows();
  ASSERT_GE(rows.size(), 4u);
  EXPECT_EQ(rows.front().t_s, 0.0);
  EXPECT_EQ(rows.front().kinetic_energy_J, 0.0);
  EXPECT_DOUBLE_EQ(rows.back().t_s, r.final_state.time_s);
  EXPECT_DOUBLE_EQ(rows.back().k1_mean, r.analysis.mean_degree_type1);
  EXPECT_EQ(rows.back().largest_cluster, r.analysis.largest_cluster);
  // The sampled rows: times 0.1, 0.2, ... s and the analysis of exactly those states.
  ASSERT_GE(sampled.size(), 3u);
  for (std::size_t k = 0; k < sampled.size(); ++k) {
    const SeriesRow& row = rows[k + 1];
    EXPECT_DOUBLE_EQ(row.t_s, sampled[k].time_s);
    const analysis::Analysis a = analysis::analyse(sampled[k]);
    EXPECT_DOUBLE_EQ(row.k_mean, a.mean_degree);
    EXPECT_EQ(row.clusters + row.monomers, a.cluster_count);
    EXPECT_GT(row.kinetic_energy_J, 0.0) << "t = " << row.t_s << " s, while propelled";
  }
  const std::string csv = series_csv(rows);
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t_s,kinetic_energy_J,k1_mean,k_mean,clusters,monomers,largest_cluster,monomer_fraction");
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, rows.size());
}

// The default sampling is a tenth of a simulated second: 100 steps at the default dt = 1 ms.
TEST(RunTimeSeries, DefaultSamplingIsATenthOfASecond) {
  const SceneConfig c = default_config();
  EXPECT_DOUBLE_EQ(c.series_every_steps * c.dt_s, 0.1);
}

}  // namespace
}  // namespace mg::run
