// Shape classification (shape_class.hpp).

#include "analysis/shape_class.hpp"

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

ShapeClass classify_shape(const ShapeFeatures& f) {
  if (f.size <= 1) return ShapeClass::Monomer;
  if (f.size == 2) return ShapeClass::Dimer;
  if (f.long_arms >= kBranchedMinArms) return ShapeClass::Branched;
  const bool acyclic = f.contacts == f.size - 1;
  const double eps = 1e-9;  // so that exact boundary values (2/3 of 6 grains) count
  const bool long_backbone = f.backbone_grains >= kChainBackboneFraction * f.size - eps;
  const bool beyond_compact = f.backbone_grains >= kCompactBackbonePerSqrtN * std::sqrt(f.size) - eps;
  if (long_backbone && (acyclic || beyond_compact)) return ShapeClass::Linear;
  if (f.asphericity >= kElongatedAsphericity) return ShapeClass::Linear;
  return ShapeClass::Globular;
}

}  // namespace mg::analysis
