#include "core/fitting/free_rotation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "core/common/status_macros.h"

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

namespace {

// A free axis within this of the preferred approach only spins the grasp about it, rad (1°).
constexpr double kSpinAxisAngle = 0.017453292519943295;

// `fit` turned by `angle` about `free`, scored there (if `polish`, polished with level-0 ISF when
// its error grew); nullopt when the turned fit is lost or worse than `max_error`.
absl::StatusOr<std::optional<IsfResult>> TurnFit(const GripperModel& gripper,
                                                 const ScenePyramid& scene, const IsfResult& fit,
                                                 const FreeRotation& free, double angle,
                                                 double max_error, bool polish,
                                                 const IsfOptions& isf,
                                                 const FreeRotationOptions& options) {
  if (std::abs(angle) < 1e-3) return std::optional<IsfResult>(fit);
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(angle, free.axis).toRotationMatrix();
  turn.translation() = free.point - turn.linear() * free.point;
  const Eigen::Isometry3d X_CG = turn * fit.X_CG;
  // About a truly free axis the turn keeps the fit: score the turned pose as it is, and polish
  // with level-0 ISF only if the error grew.
  IsfResult turned = RescoreMovedFit(gripper, scene, fit, X_CG, fit.width, isf);
  if (polish && (!turned.ok() || turned.fit_error > max_error)) {
    IsfOptions level0 = isf;
    level0.levels = 1;
    level0.max_iterations = options.polish_iterations;
    FITGRASP_ASSIGN_OR_RETURN(turned, RunIsf(gripper, scene, X_CG, fit.width, level0));
    turned.total_iterations += fit.total_iterations;
    turned.ipfo_rounds += fit.ipfo_rounds;
    turned.iterations_per_level = fit.iterations_per_level;
  }
  if (!turned.ok() || turned.fit_error > max_error) return std::optional<IsfResult>();
  return std::optional<IsfResult>(std::move(turned));
}

}  // namespace

std::optional<FreeRotation> FreeRotationOfFit(const GripperModel& gripper,
                                              const ScenePyramid& scene, const IsfResult& fit,
                                              const IsfOptions& isf,
                                              const FreeRotationOptions& options) {
  if (!fit.ok()) return std::nullopt;
  const Correspondences pairs = Level0Pairs(gripper, scene, fit.X_CG, fit.width, isf);
  if (pairs.status != MatchStatus::kOk) return std::nullopt;
  return FindFreeRotation(pairs, options.max_ratio);
}

absl::StatusOr<std::vector<FreeRotationMember>> TurnAboutFreeRotation(
    const GripperModel& gripper, const ScenePyramid& scene, const IsfResult& fit,
    const FreeRotation& free, const Eigen::Vector3d& preferred_approach_C,
    const std::vector<double>& tilts_rad, const IsfOptions& isf,
    const FreeRotationOptions& options) {
  std::vector<FreeRotationMember> members;
  if (!fit.ok()) return members;
  // Angle about the axis that brings z_G closest to the preferred approach.
  const Eigen::Vector3d a = preferred_approach_C.normalized();
  const Eigen::Vector3d z = fit.X_CG.linear().col(2);
  const Eigen::Vector3d z_perp = z - z.dot(free.axis) * free.axis;
  // About an axis along the preferred approach no turn changes the approach angle: the members
  // only spin (from ISF's orientation).
  const double theta = std::abs(free.axis.dot(a)) > std::cos(kSpinAxisAngle)
                           ? 0.0
                           : std::atan2(free.axis.cross(z_perp).dot(a), z_perp.dot(a));
  const double max_error =
      std::max(options.max_error_growth * fit.fit_error, fit.fit_error + options.error_slack);
  for (const double tilt : tilts_rad) {
    absl::StatusOr<std::optional<IsfResult>> member =
        TurnFit(gripper, scene, fit, free, theta + tilt, max_error,
                tilt == 0.0 || options.polish_tilted, isf, options);
    if (!member.ok()) return member.status();
    if (member->has_value()) {
      members.push_back({tilt, **std::move(member)});
    } else if (tilt == 0.0) {
      members.push_back({tilt, fit});  // The aligned fit is worse: keep ISF's own orientation.
    }
  }
  return members;
}

absl::StatusOr<IsfResult> AlignFreeRotation(const GripperModel& gripper, const ScenePyramid& scene,
                                            const IsfResult& fit,
                                            const Eigen::Vector3d& preferred_approach_C,
                                            const IsfOptions& isf,
                                            const FreeRotationOptions& options) {
  const std::optional<FreeRotation> free = FreeRotationOfFit(gripper, scene, fit, isf, options);
  if (!free) return fit;
  FITGRASP_ASSIGN_OR_RETURN(
      std::vector<FreeRotationMember> aligned,
      TurnAboutFreeRotation(gripper, scene, fit, *free, preferred_approach_C, {0.0}, isf, options));
  if (aligned.empty()) return fit;
  return std::move(aligned.front().fit);
}

}  // namespace fitgrasp
