#include <gtest/gtest.h>

#include <cmath>

#include "sweep/csv_table.hpp"
#include "sweep/results_table.hpp"
#include "sweep/statistics.hpp"

namespace {
using namespace mg::sweep;

RunRecord record(const std::string& group, double mu, std::uint64_t seed, double k1, int clusters, int monomers,
                 int linear, const std::string& stop = "kinetic_energy") {
  RunRecord r;
  r.group = group;
  r.group_hash = "h-" + group;
  r.hash = group + std::to_string(seed);
  r.mixture = "DD";
  r.dipole_ratio = mu;
  r.mix_ratio = 1.0;
  r.axes = {{"scene.mixture", "DD"}, {"scene.dipole_ratio", std::to_string(int(mu))}, {"scene.mix_ratio", "1"}};
  r.seed = seed;
  r.n_grains = 10;
  r.k1 = k1;
  r.k = k1 / 2;
  r.cluster_count = clusters;
  r.shape_counts[0] = monomers;
  r.shape_counts[3] = linear;
  r.monomer_fraction = double(monomers) / clusters;
  r.stop_reason = stop;
  r.cpu_seconds = 1.0 + static_cast<double>(seed);  // 2, 3, 4, ... s
  r.size_histogram = {0, monomers, 0, 0, 1};
  return r;
}

// Hand computation, tolerance 1e-9: k1 = 1, 2, 4 gives mean 7/3, sample sd sqrt(7/3)
// (divisor n - 1 = 2: (16 + 1 + 25)/9/2), se = sd/sqrt(3); the unstable run is left out.
TEST(SweepAggregate, MeanSdAndStandardErrorMatchHandComputation) {
  std::vector<RunRecord> recs = {
      record("DD_mu1_phi1", 1, 1, 1.0, 4, 2, 1), record("DD_mu1_phi1", 1, 2, 2.0, 5, 1, 0),
      record("DD_mu1_phi1", 1, 3, 4.0, 2, 0, 2), record("DD_mu1_phi1", 1, 4, 99.0, 1, 0, 0, "unstable"),
      record("DD_mu5_phi1", 5, 1, 3.0, 4, 4, 0)};
  sort_records(recs);
  const CsvTable t = parse_csv(aggregate_csv(recs), "aggregate.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  const double tol = 1e-9;
  EXPECT_EQ(t.number(0, t.column("n")), 3);
  EXPECT_EQ(t.number(0, t.column("n_unstable")), 1);
  EXPECT_NEAR(t.number(0, t.column("k1_mean")), 7.0 / 3.0, tol);
  EXPECT_NEAR(t.number(0, t.column("k1_sd")), std::sqrt(7.0 / 3.0), tol);
  EXPECT_NEAR(t.number(0, t.column("k1_se")), std::sqrt(7.0 / 3.0) / std::sqrt(3.0), tol);
  EXPECT_NEAR(t.number(0, t.column("k_mean")), 7.0 / 6.0, tol);
  EXPECT_NEAR(t.number(0, t.column("cluster_count_mean")), 11.0 / 3.0, tol);
  // cluster counts 4, 5, 2: sd = sqrt(((1/3)^2 + (4/3)^2 + (5/3)^2)/2) = sqrt(7/3)
  EXPECT_NEAR(t.number(0, t.column("cluster_count_sd")), std::sqrt(7.0 / 3.0), tol);
  // Monomer fractions 2/4, 1/5, 0/2: mean 0.7/3.
  EXPECT_NEAR(t.number(0, t.column("monomer_fraction_mean")), 0.7 / 3.0, tol);
  // Linear fractions 1/4, 0, 2/2.
  EXPECT_NEAR(t.number(0, t.column("frac_linear_mean")), 1.25 / 3.0, tol);
  EXPECT_NEAR(t.number(0, t.column("cpu_seconds_mean")), 3.0, tol);  // seeds 1-3: 2, 3, 4 s
  // One seed: no spread can be estimated; sd and se are NaN, not 0.
  EXPECT_EQ(t.number(1, t.column("n")), 1);
  EXPECT_NEAR(t.number(1, t.column("k1_mean")), 3.0, tol);
  EXPECT_TRUE(std::isnan(t.number(1, t.column("k1_sd"))));
  EXPECT_TRUE(std::isnan(t.number(1, t.column("k1_se"))));
}

TEST(SweepAggregate, SampleStatsOfTwoValues) {
  const SampleStats s = sample_stats({2.0, 4.0});  // mean 3, sd sqrt(2), se 1
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.sd, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.se, 1.0, 1e-12);
}

// results.csv has one row per run with the point's parameters and seed.
TEST(SweepAggregate, ResultsHaveOneRowPerRun) {
  std::vector<RunRecord> recs = {record("DD_mu5_phi1", 5, 1, 3.0, 4, 4, 0), record("DD_mu1_phi1", 1, 2, 2.0, 5, 1, 0)};
  sort_records(recs);
  const CsvTable t = parse_csv(results_csv(recs), "results.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.column("point")], "DD_mu1_phi1");  // sorted by dipole ratio
  EXPECT_EQ(t.number(0, t.column("seed")), 2);
  EXPECT_EQ(t.number(1, t.column("k1_mean")), 3.0);
  EXPECT_EQ(t.rows[1][t.column("stop_reason")], "kinetic_energy");
}

// Cluster sizes: size 1 holds monomers/N_grains of the grains, size 4 holds 4/10.
TEST(SweepAggregate, ClusterSizeFractionsAreMeansOverSeeds) {
  std::vector<RunRecord> recs = {record("DD_mu1_phi1", 1, 1, 1.0, 4, 2, 1), record("DD_mu1_phi1", 1, 2, 2.0, 5, 4, 0)};
  const CsvTable t = parse_csv(cluster_sizes_csv(recs), "cluster_sizes.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.number(0, t.column("size")), 1);
  EXPECT_NEAR(t.number(0, t.column("clusters_per_run")), 3.0, 1e-12);
  EXPECT_NEAR(t.number(0, t.column("grain_fraction")), 0.3, 1e-12);
  EXPECT_NEAR(t.number(1, t.column("grain_fraction")), 0.4, 1e-12);
}

}  // namespace
