#include "core/planning/surface_under_pads.h"

#include <algorithm>
#include <cmath>

namespace fitgrasp {

void ForEachPointUnderSamples(
    const GripperModel& gripper, const SceneLevel& surface, const IsfResult& fit,
    double lateral_radius, double max_depth, double max_normal_angle,
    const std::function<void(int sample, int point, double along)>& visit) {
  const ContactSamples& samples = gripper.contact_samples(0);
  const Eigen::Matrix3Xd p_GP = gripper.ContactPointsAtWidth(0, fit.width);
  const Eigen::Isometry3d X_GC = fit.X_CG.inverse();
  const double cos_facing = std::cos(max_normal_angle);
  const double radius = std::hypot(lateral_radius, max_depth);
  for (int s = 0; s < samples.size(); ++s) {
    const Eigen::Vector3d c_C = fit.X_CG * Eigen::Vector3d(p_GP.col(s));
    const Eigen::Vector3d n = samples.n_G.col(s);  // Toward the part.
    for (const Neighbor& nb : surface.index.WithinRadius(c_C, radius)) {
      const Eigen::Vector3d d =
          X_GC * Eigen::Vector3d(surface.points.col(nb.index)) - Eigen::Vector3d(p_GP.col(s));
      const double along = d.dot(n);
      if ((d - along * n).norm() > lateral_radius) continue;
      const Eigen::Vector3d normal_G =
          X_GC.linear() * Eigen::Vector3d(surface.normals.col(nb.index));
      if (-normal_G.dot(n) < cos_facing) continue;
      visit(s, nb.index, along);
    }
  }
}

IsfResult MovedFitOrKept(const GripperModel& gripper, const ScenePyramid& scene,
                         const IsfResult& fit, const Eigen::Isometry3d& X_CG, double width,
                         const IsfOptions& isf_options) {
  const double clamped = std::clamp(width, gripper.min_width(), gripper.max_width());
  IsfResult moved = RescoreMovedFit(gripper, scene, fit, X_CG, clamped, isf_options);
  if (!moved.ok()) return fit;
  moved.width_at_limit = width != clamped;
  return moved;
}

}  // namespace fitgrasp
