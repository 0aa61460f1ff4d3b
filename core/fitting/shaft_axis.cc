#include "core/fitting/shaft_axis.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

namespace fitgrasp {

std::optional<Eigen::Vector3d> ShaftAxis(const ScenePyramid& scene, const FreeRotation& free,
                                         const ShaftAxisOptions& options) {
  if (scene.num_levels() == 0 || !(free.axis.norm() > 0.0)) return std::nullopt;
  const SceneLevel& level = scene.level(0);
  const Eigen::Vector3d a = free.axis.normalized();
  std::vector<int> side;
  std::vector<double> rho;
  for (const Neighbor& n : level.index.WithinRadius(free.point, options.reach)) {
    if (std::abs(level.normals.col(n.index).dot(a)) > options.max_normal_along) continue;
    const Eigen::Vector3d d = level.points.col(n.index) - free.point;
    side.push_back(n.index);
    rho.push_back((d - d.dot(a) * a).norm());
  }
  if (static_cast<int>(side.size()) < options.min_points) return std::nullopt;
  std::vector<double> sorted = rho;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  const double radius = sorted[sorted.size() / 2];
  int count = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < side.size(); ++i) {
    if (std::abs(rho[i] - radius) > options.radial_band) continue;
    const Eigen::Vector3d d = level.points.col(side[i]) - free.point;
    sum += d;
    outer += d * d.transpose();
    ++count;
  }
  if (count < options.min_points) return std::nullopt;
  const Eigen::Vector3d mean = sum / count;
  const Eigen::Matrix3d covariance = outer / count - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  const Eigen::Vector3d values = eig.eigenvalues();  // Ascending.
  if (!(values[2] >= options.min_elongation * values[1])) return std::nullopt;
  Eigen::Vector3d axis = eig.eigenvectors().col(2).normalized();
  if (axis.dot(a) < 0.0) axis = -axis;
  if (std::acos(std::clamp(axis.dot(a), -1.0, 1.0)) > options.max_angle) return std::nullopt;
  return axis;
}

}  // namespace fitgrasp
