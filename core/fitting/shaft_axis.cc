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
  // A round part's normals are square to its axis: the axis is the direction least along
  // them (smallest eigenvector of their scatter), wherever the points lie and whatever their
  // radius (a stepped shaft's sections agree).
  int count = 0;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Neighbor& n : level.index.WithinRadius(free.point, options.reach)) {
    const Eigen::Vector3d normal = level.normals.col(n.index);
    if (std::abs(normal.dot(a)) > options.max_normal_along) continue;
    scatter += normal * normal.transpose();
    ++count;
  }
  if (count < options.min_points) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter / count);
  const Eigen::Vector3d values = eig.eigenvalues();  // Ascending.
  if (!(values[1] >= options.min_elongation * values[0])) return std::nullopt;
  Eigen::Vector3d axis = eig.eigenvectors().col(0).normalized();
  if (axis.dot(a) < 0.0) axis = -axis;
  if (std::acos(std::clamp(axis.dot(a), -1.0, 1.0)) > options.max_angle) return std::nullopt;
  return axis;
}

}  // namespace fitgrasp
