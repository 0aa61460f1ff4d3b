#include "core/geometry/circle_fit.h"

#include <cmath>

#include <Eigen/Dense>

namespace fitgrasp {

std::optional<Circle2d> FitCircleAlgebraic(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return std::nullopt;
  Eigen::MatrixX3d A(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << points[i].x(), points[i].y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = -points[i].squaredNorm();
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  const Eigen::Vector2d centre(-0.5 * c(0), -0.5 * c(1));
  const double r2 = centre.squaredNorm() - c(2);
  if (!(r2 > 0.0)) return std::nullopt;  // Also NaN.
  return Circle2d{centre, std::sqrt(r2)};
}

}  // namespace fitgrasp
