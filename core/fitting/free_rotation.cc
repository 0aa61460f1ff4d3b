#include "core/fitting/free_rotation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace fitgrasp {

std::optional<FreeRotation> FindFreeRotation(const Correspondences& c, double max_ratio) {
  if (c.size() < 6) return std::nullopt;
  const Eigen::Vector3d centroid = c.p.rowwise().mean();
  Eigen::Matrix<double, 6, 6> H;
  Eigen::Matrix<double, 6, 1> g;
  PalmNormalEquations(c, /*alpha=*/0.0, centroid, &H, &g);
  const Eigen::Matrix3d H_rr = H.topLeftCorner<3, 3>();
  const Eigen::Matrix3d H_rt = H.topRightCorner<3, 3>();
  // Translations the pairs leave free (sliding along a cylinder) get a tiny stiffness.
  const Eigen::Matrix3d H_tt =
      H.bottomRightCorner<3, 3>() +
      1e-9 * (H.bottomRightCorner<3, 3>().trace() + 1e-12) * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d H_tt_inv = H_tt.inverse();
  const Eigen::Matrix3d S = H_rr - H_rt * H_tt_inv * H_rt.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S);
  const double mean = S.trace() / 3.0;
  if (!(mean > 0.0)) return std::nullopt;
  const double ratio = eig.eigenvalues()[0] / mean;
  if (ratio > max_ratio) return std::nullopt;
  FreeRotation free;
  free.axis = eig.eigenvectors().col(0).normalized();
  const Eigen::Vector3d v = -H_tt_inv * H_rt.transpose() * free.axis;  // Coupled translation.
  free.point = centroid + free.axis.cross(v);  // Screw axis through c + ω × v.
  free.stiffness_ratio = ratio;
  return free;
}

absl::StatusOr<IsfResult> AlignFreeRotation(const GripperModel& gripper, const ScenePyramid& scene,
                                            const IsfResult& fit,
                                            const Eigen::Vector3d& preferred_approach_C,
                                            const IsfOptions& isf,
                                            const FreeRotationOptions& options) {
  if (!fit.ok()) return fit;
  const Eigen::Matrix3Xd p =
      (fit.X_CG.linear() * gripper.ContactPointsAtWidth(0, fit.width)).colwise() +
      fit.X_CG.translation();
  const Correspondences pairs =
      MatchCorrespondences(p, fit.X_CG.linear() * gripper.contact_samples(0).n_G,
                           gripper.contact_samples(0).side, scene.level(0), isf.correspondence);
  if (pairs.status != MatchStatus::kOk) return fit;
  const std::optional<FreeRotation> free = FindFreeRotation(pairs, options.max_ratio);
  if (!free) return fit;
  // Angle about the axis that brings z_G closest to the preferred approach.
  const Eigen::Vector3d a = preferred_approach_C.normalized();
  const Eigen::Vector3d z = fit.X_CG.linear().col(2);
  const Eigen::Vector3d z_perp = z - z.dot(free->axis) * free->axis;
  if (z_perp.norm() < 1e-6) return fit;
  const double theta = std::atan2(free->axis.cross(z_perp).dot(a), z_perp.dot(a));
  if (std::abs(theta) < 1e-3) return fit;
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(theta, free->axis).toRotationMatrix();
  turn.translation() = free->point - turn.linear() * free->point;
  // About a truly free axis the turn keeps the fit: score the turned pose as it is, and polish
  // with level-0 ISF only if the error grew.
  const double max_error =
      std::max(options.max_error_growth * fit.fit_error, fit.fit_error + options.error_slack);
  absl::StatusOr<IsfResult> aligned = EvaluateFit(gripper, scene, turn * fit.X_CG, fit.width, isf);
  if (!aligned->ok() || aligned->fit_error > max_error) {
    IsfOptions polish = isf;
    polish.levels = 1;
    polish.max_iterations = options.polish_iterations;
    aligned = RunIsf(gripper, scene, turn * fit.X_CG, fit.width, polish);
    if (!aligned.ok()) return aligned.status();
  }
  if (!aligned->ok() || aligned->fit_error > max_error) {
    return fit;
  }
  aligned->total_iterations += fit.total_iterations;
  aligned->ipfo_rounds += fit.ipfo_rounds;
  aligned->iterations_per_level = fit.iterations_per_level;
  return aligned;
}

}  // namespace fitgrasp
