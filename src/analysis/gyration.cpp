// 2D gyration tensor with Eigen (gyration.hpp).

#include "analysis/gyration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace mg::analysis {

Gyration gyration(const State& s, const std::vector<int>& members) {
  Gyration out;
  if (members.size() < 2) return out;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int m : members) mean += Eigen::Vector2d(s.grains[m].x_d, s.grains[m].y_d);
  mean /= static_cast<double>(members.size());
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for (int m : members) {
    const Eigen::Vector2d r = Eigen::Vector2d(s.grains[m].x_d, s.grains[m].y_d) - mean;
    S += r * r.transpose();
  }
  S /= static_cast<double>(members.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver;
  solver.computeDirect(S, Eigen::EigenvaluesOnly);  // closed form for 2 x 2
  // Eigenvalues come ascending; rounding can leave a tiny negative one for a straight line.
  out.l1_d2 = std::max(0.0, solver.eigenvalues()(1));
  out.l2_d2 = std::max(0.0, solver.eigenvalues()(0));
  const double trace = out.l1_d2 + out.l2_d2;
  out.radius_of_gyration_d = std::sqrt(trace);
  if (trace > 0) {
    const double diff = out.l1_d2 - out.l2_d2;
    out.asphericity = diff * diff / (trace * trace);
  }
  return out;
}

}  // namespace mg::analysis
