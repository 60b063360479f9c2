#pragma once
// Shape classes of clusters from a few topological and geometric features
// (docs/analysis.md "Shape classes" gives the reasoning behind each threshold).

#include "analysis/analysis.hpp"

namespace mg::analysis {

// Arms shorter than this (single side grains) do not make a cluster branched.
inline constexpr int kMinArmGrains = 2;
// A cluster with at least this many long arms is branched (a chain has two ends).
inline constexpr int kBranchedMinArms = 3;
// A cluster is one grain thick ("thin") when it has fewer independent cycles
// (contacts - size + 1) per grain than this. The sparsest compact patch, a 2 x 2 square, has
// exactly 1 per 4 grains (an n x n square patch (n - 1)^2 per n^2, a hexagonal one about 2 per
// grain); a chain only gets a cycle where a grain touches two grains that touch each other.
inline constexpr double kThinMaxCyclesPerGrain = 0.25;
// A thin cluster is a chain when its backbone holds at least 2/3 of its grains (a chain
// with a few side grains), or at least kCompactBackbonePerSqrtN sqrt(N) grains: more than the
// longest path through a compact patch of N grains (2 n - 1 for an n x n square patch, fewer
// for a hexagonal one), which for large N admits chains with many side grains and loops.
inline constexpr double kChainBackboneFraction = 2.0 / 3.0;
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
