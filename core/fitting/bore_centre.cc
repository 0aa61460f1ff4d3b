#include "core/fitting/bore_centre.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace fitgrasp {

std::optional<Eigen::Vector3d> BoreCentre(const ScenePyramid& scene, const Eigen::Isometry3d& X_CG,
                                          double radius, double z_min_G, double z_max_G,
                                          const BoreCentreOptions& options) {
  if (!(radius > 0.0) || !(z_max_G >= z_min_G) || scene.num_levels() == 0) return std::nullopt;
  const SceneLevel& level = scene.level(0);
  const double outer = radius + options.radial_band;
  const double reach = std::hypot(outer, std::max(std::abs(z_min_G), std::abs(z_max_G)));
  const Eigen::Isometry3d X_GC = X_CG.inverse();
  std::vector<Eigen::Vector2d> wall;
  for (const Neighbor& n : level.index.WithinRadius(X_CG.translation(), reach)) {
    const Eigen::Vector3d p_G = X_GC * level.points.col(n.index);
    if (p_G.z() < z_min_G || p_G.z() > z_max_G) continue;
    const double rho = p_G.head<2>().norm();
    if (std::abs(rho - radius) > options.radial_band) continue;
    // A wall faces across the approach; a ring's top face (within the band at its rim) does not.
    if (std::abs(X_GC.linear().row(2).dot(level.normals.col(n.index))) > options.max_normal_z) {
      continue;
    }
    wall.push_back(p_G.head<2>());
  }
  if (static_cast<int>(wall.size()) < options.min_points) return std::nullopt;
  const double cos_chord = std::cos(options.chord_angle);
  const auto near_chord = std::count_if(wall.begin(), wall.end(), [&](const Eigen::Vector2d& q) {
    return std::abs(q.x()) >= cos_chord * q.norm();
  });
  if (2 * near_chord < options.min_points) return std::nullopt;
  // x² + y² + D x + E y + F = 0 in least squares (Kåsa's circle fit).
  Eigen::MatrixX3d A(wall.size(), 3);
  Eigen::VectorXd b(wall.size());
  for (size_t i = 0; i < wall.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << wall[i].x(), wall[i].y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = -wall[i].squaredNorm();
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  const Eigen::Vector2d centre(-0.5 * c(0), -0.5 * c(1));
  const double r2 = centre.squaredNorm() - c(2);
  if (!(r2 > 0.0) || std::abs(std::sqrt(r2) - radius) > options.max_radius_error) {
    return std::nullopt;
  }
  // Along the jaw (y_G) the two blades touching opposite walls already centre the grasp; the
  // circle only says how far along the chord (x_G) the axis lies.
  return X_CG * Eigen::Vector3d(centre.x(), 0.0, 0.0);
}

}  // namespace fitgrasp
