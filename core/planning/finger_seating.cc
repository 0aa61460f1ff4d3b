#include "core/planning/finger_seating.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace fitgrasp {

absl::StatusOr<IsfResult> SeatFingers(const GripperModel& gripper, const ScenePyramid& scene,
                                      const IsfResult& fit, const IsfOptions& isf_options,
                                      const FingerSeatingOptions& options) {
  const SceneLevel& surface = scene.level(0);
  const ContactSamples& samples = gripper.contact_samples(0);
  const Eigen::Matrix3Xd p_GP = gripper.ContactPointsAtWidth(0, fit.width);
  const Eigen::Isometry3d X_GC = fit.X_CG.inverse();
  const double cos_facing = std::cos(options.max_normal_angle);
  const double radius = std::hypot(options.lateral_radius, options.max_depth);
  // Per finger (side −1, +1): how deep each sample's face lies behind the surface under it.
  std::array<std::vector<double>, 2> depths;
  for (int s = 0; s < samples.size(); ++s) {
    const Eigen::Vector3d c_C = fit.X_CG * Eigen::Vector3d(p_GP.col(s));
    const Eigen::Vector3d n = samples.n_G.col(s);  // Toward the part.
    double deepest = 0.0;
    for (const Neighbor& nb : surface.index.WithinRadius(c_C, radius)) {
      const Eigen::Vector3d d =
          X_GC * Eigen::Vector3d(surface.points.col(nb.index)) - Eigen::Vector3d(p_GP.col(s));
      const double along = d.dot(n);  // < 0: the surface point is behind the face.
      if (along >= 0.0 || (d - along * n).norm() > options.lateral_radius) continue;
      const Eigen::Vector3d normal_G =
          X_GC.linear() * Eigen::Vector3d(surface.normals.col(nb.index));
      if (-normal_G.dot(n) < cos_facing) continue;
      deepest = std::max(deepest, -along);
    }
    deepest -= options.noise_sigmas * options.noise * std::abs(n.z());
    if (deepest > 0.0) depths[samples.side(s) < 0 ? 0 : 1].push_back(deepest);
  }
  std::array<double, 2> out = {0.0, 0.0};
  for (int f = 0; f < 2; ++f) {
    std::vector<double>& d = depths[static_cast<size_t>(f)];
    if (d.empty()) continue;
    const size_t k = std::min(
        d.size() - 1, static_cast<size_t>(options.outlier_share * static_cast<double>(d.size())));
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end(),
                     std::greater<>());
    out[static_cast<size_t>(f)] = d[k];
  }
  if (out[0] <= 0.0 && out[1] <= 0.0) return fit;
  // Each finger backs off the part: for an external grip finger −1 moves toward −y_G and
  // finger +1 toward +y_G (the jaws open), for an internal one the other way (they close).
  const double sign = gripper.release_sign();
  const double width = fit.width + sign * (out[0] + out[1]);
  Eigen::Isometry3d X_CG = fit.X_CG;
  X_CG.translation() += (sign * 0.5 * (out[1] - out[0])) * fit.X_CG.linear().col(1);
  const double clamped = std::clamp(width, gripper.min_width(), gripper.max_width());
  IsfResult seated = RescoreMovedFit(gripper, scene, fit, X_CG, clamped, isf_options);
  if (!seated.ok()) return fit;
  seated.width_at_limit = width != clamped;
  return seated;
}

}  // namespace fitgrasp
