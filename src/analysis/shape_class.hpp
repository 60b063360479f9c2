#pragma once
// Shape classes of clusters from a few topological and geometric features
// (docs/analysis.md "Shape classes" gives the reasoning behind each threshold).

#include "analysis/analysis.hpp"

namespace mg::analysis {

// An arm (a long arm, or a side branch) holds at least max(kMinArmGrains, ceil(backbone /
// 6)) grains (min_arm_grains): single side grains never make a cluster branched, and an arm
// is long against the chain it leaves, so that a long chain with a fork of two or three
// grains at one end stays a chain, as it looks, while a Y of three arms of 5 is branched.
inline constexpr int kMinArmGrains = 2;
inline constexpr double kMinArmPerBackbone = 1.0 / 6.0;
int min_arm_grains(int backbone_grains);
// A cluster with at least this many long arms is branched (a chain has two ends).
inline constexpr int kBranchedMinArms = 3;
// A side branch (graph_topology.hpp, count_side_branches) reaches min_arm_grains hops from
// the backbone, with as many backbone grains on either side of where it touches it, and
// touches it at backbone positions at most kBranchMaxAttachSpan apart: one junction grain,
// or the two or three grains of a kink. One side branch makes a cluster branched: with the
// backbone's two ends it is a third arm, wherever single side grains sit along it (they cut
// the leaf-to-junction walk of the long arms short, not the side branch).
inline constexpr int kBranchMaxAttachSpan = 2;
inline constexpr int kBranchedMinSideBranches = 1;
// A cluster is one grain thick ("thin") when it has fewer independent cycles
// (contacts - size + 1) per grain than this. The sparsest compact patch, a 2 x 2 square, has
// exactly 1 per 4 grains (an n x n square patch (n - 1)^2 per n^2, a hexagonal one about 2 per
// grain); a chain only gets a cycle where a grain touches two grains that touch each other.
inline constexpr double kThinMaxCyclesPerGrain = 0.25;
// A thin cluster is a chain when its backbone holds at least 2/3 of its grains (a chain
// with a few side grains), or at least kCompactBackbonePerSqrtN sqrt(N) grains: more than the
// longest path through a compact patch of N grains (2 n - 1 for an n x n square patch, fewer
// for a hexagonal one), which for large N admits chains with many side grains and loops.
// A thick cluster is a chain (with small compact lobes or thick stretches along it) when its
// backbone holds both: 2/3 of its grains, and more than a compact patch's longest path,
// which keeps the small patches whose few grains nearly all lie on one path (a triangle, a
// 2 x 2 square, a rhombus of 4, a 2 x 3 block) globular.
inline constexpr double kChainBackboneFraction = 2.0 / 3.0;
inline constexpr double kCompactBackbonePerSqrtN = 2.0;
// Gyration ellipse aspect ratio sqrt(l1 / l2) >= 3, i.e. asphericity ((9 - 1)/(9 + 1))^2,
// makes any other cluster (a ribbon several grains thick, a chain with stubs) linear.
inline constexpr double kElongatedAsphericity = 0.64;
// A cluster is compact only with a radius of gyration of at most this many d times sqrt(N):
// 1.5 times a square patch's (sqrt((n^2 - 1) / 6) d for n x n, about 0.41 d sqrt(N)), 1.6
// times a hexagonal patch's (about 0.37 d sqrt(N)). Above it, any other cluster is linear
// (a chain bent or folded, with lobes too big for the backbone rule).
inline constexpr double kCompactMaxGyrationPerSqrtN = 0.6;

struct ShapeFeatures {
  int size = 0;             // grains
  int contacts = 0;         // edges inside the cluster
  int long_arms = 0;        // count_long_arms(.., min_arm_grains(backbone))
  int backbone_grains = 0;  // grains on the longest path (exact for trees, else a lower bound)
  double asphericity = 0;
  int side_branches = 0;    // count_side_branches(.., min_arm_grains(backbone), kBranchMaxAttachSpan)
  double radius_of_gyration_d = 0;  // of the grain centroids (gyration.hpp), in d
};

ShapeClass classify_shape(const ShapeFeatures& f);

}  // namespace mg::analysis
