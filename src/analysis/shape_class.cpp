// Shape classification (shape_class.hpp).

#include "analysis/shape_class.hpp"

#include <algorithm>
#include <cmath>

namespace mg::analysis {

std::string shape_class_name(ShapeClass c) {
  switch (c) {
    case ShapeClass::Monomer: return "monomer";
    case ShapeClass::Dimer: return "dimer";
    case ShapeClass::Globular: return "globular";
    case ShapeClass::Linear: return "linear";
    case ShapeClass::Branched: return "branched";
  }
  return "unknown";
}

int min_arm_grains(int backbone_grains) {
  const double eps = 1e-9;  // backbone / 6 exactly an integer needs no extra grain
  return std::max(kMinArmGrains, static_cast<int>(std::ceil(kMinArmPerBackbone * backbone_grains - eps)));
}

ShapeClass classify_shape(const ShapeFeatures& f) {
  if (f.size <= 1) return ShapeClass::Monomer;
  if (f.size == 2) return ShapeClass::Dimer;
  if (f.long_arms >= kBranchedMinArms || f.side_branches >= kBranchedMinSideBranches) return ShapeClass::Branched;
  const double eps = 1e-9;  // so that exact boundary values count as documented
  const double cycles_per_grain = static_cast<double>(f.contacts - f.size + 1) / f.size;
  const bool thin = cycles_per_grain < kThinMaxCyclesPerGrain - eps;
  const double by_fraction = kChainBackboneFraction * f.size;
  const double past_patch = kCompactBackbonePerSqrtN * std::sqrt(f.size);
  // Thin: either bound makes a chain; thick: both (shape_class.hpp).
  const double chain_backbone = thin ? std::min(by_fraction, past_patch) : std::max(by_fraction, past_patch);
  if (f.backbone_grains >= chain_backbone - eps) return ShapeClass::Linear;
  if (f.asphericity >= kElongatedAsphericity) return ShapeClass::Linear;
  if (f.radius_of_gyration_d > kCompactMaxGyrationPerSqrtN * std::sqrt(f.size) + eps) return ShapeClass::Linear;
  return ShapeClass::Globular;
}

}  // namespace mg::analysis
