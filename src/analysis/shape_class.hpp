#pragma once
// Shape classes of clusters from a few topological and geometric features
// (docs/analysis.md "Shape classes" gives the reasoning behind each threshold).

#include "analysis/analysis.hpp"

namespace mg::analysis {

// Arms shorter than this (single side grains) do not make a cluster branched.
inline constexpr int kMinArmGrains = 2;
// A cluster with at least this many long arms is branched (a chain has two ends).
inline constexpr int kBranchedMinArms = 3;
// A cluster whose longest path holds at least this fraction of its grains is a (possibly
// curved) chain with at most a few side grains ...
inline constexpr double kChainBackboneFraction = 2.0 / 3.0;
// ... provided, when it has cycles, that this path is also longer than the longest path
// through a compact patch of as many grains: kCompactBackbonePerSqrtN sqrt(N) grains (a
// square patch of n x n grains has 2 n - 1 on its longest path, a hexagonal one fewer).
inline constexpr double kCompactBackbonePerSqrtN = 2.0;
// Gyration ellipse aspect ratio sqrt(l1 / l2) >= 3, i.e. asphericity ((9 - 1)/(9 + 1))^2,
// makes any other cluster (a ribbon several grains thick, a chain with stubs) linear.
inline constexpr double kElongatedAsphericity = 0.64;

struct ShapeFeatures {
  int size = 0;             // grains
  int contacts = 0;         // edges inside the cluster
  int long_arms = 0;        // count_long_arms(.., kMinArmGrains)
  int backbone_grains = 0;  // grains on the longest path (exact for trees, else a lower bound)
  double asphericity = 0;
};

ShapeClass classify_shape(const ShapeFeatures& f);

}  // namespace mg::analysis
