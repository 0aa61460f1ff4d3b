#pragma once

#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/fitting/isf.h"

namespace fitgrasp {

/// A rotation the fit does not constrain (e.g. about the axis of a round part in a groove):
/// the line through `point` along `axis` (unit), both in the scene frame.
struct FreeRotation {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double stiffness_ratio = 0.0;  ///< Its stiffness / mean rotational stiffness (0 = free).
};

/// The least-constrained rotation of pairs `c` after the best compensating translation (the
/// smallest eigenvector of the rotation block's Schur complement of the point-to-plane normal
/// matrix), if its stiffness is below `max_ratio` of the mean. Only the contact geometry counts:
/// the normal-opposition term would add spurious stiffness from faceted normals.
std::optional<FreeRotation> FindFreeRotation(const Correspondences& c, double max_ratio = 0.06);

/// Options for AlignFreeRotation.
struct FreeRotationOptions {
  /// What counts as free (see FindFreeRotation). Sensor noise stiffens a free rotation: a
  /// 20 mm shaft in the 20 mm groove measured 0.06–0.13 on a simulated stereo cloud.
  double max_ratio = 0.15;
  /// Accept the aligned fit only if its fit error is at most this factor of the original's, or
  /// at most error_slack (m²) above it: a near-perfect fit (1e-8 m² on a clean cylinder) may
  /// grow by more than the factor and still be near-perfect (the planner's score halves at 1e-6).
  double max_error_growth = 1.5;
  double error_slack = 1e-7;
  int polish_iterations = 40;  ///< Level-0 ISF iterations after the turn.
  /// Polish tilted family members too (TurnAboutFreeRotation). Off: a member is kept only if it
  /// fits as turned, i.e. the rotation is truly free there; polishing each of four members
  /// tripled BM_PlanSingleObject's time (keyed shaft: its key flat makes the turn cost error).
  bool polish_tilted = false;
};

/// Past the paper: when the converged fit `fit` leaves a rotation free, ISF's final orientation
/// about it is arbitrary (and often tilts the approach into the floor). Turns the fit about that
/// axis to bring its approach z_G as close as possible to `preferred_approach_C`, then polishes
/// with level-0 ISF. Returns the aligned fit, or `fit` unchanged when nothing is free, the
/// turn is negligible, or the polished fit is worse. Errors: only for bad options.
absl::StatusOr<IsfResult> AlignFreeRotation(const GripperModel& gripper, const ScenePyramid& scene,
                                            const IsfResult& fit,
                                            const Eigen::Vector3d& preferred_approach_C,
                                            const IsfOptions& isf = {},
                                            const FreeRotationOptions& options = {});

/// The free rotation of converged fit `fit` (FindFreeRotation over its level-0 pairs), if any.
std::optional<FreeRotation> FreeRotationOfFit(const GripperModel& gripper,
                                              const ScenePyramid& scene, const IsfResult& fit,
                                              const IsfOptions& isf = {},
                                              const FreeRotationOptions& options = {});

/// Past the paper: a fit that leaves a rotation free stands for a family of equally good grasps
/// (a shaft in a groove can be taken from straight above or from either side). Returns one
/// member per entry of `tilts_rad`: `fit` turned about `free` (FreeRotationOfFit) to the aligned
/// orientation of AlignFreeRotation and then by that signed angle more (polished only if
/// options.polish_tilted), kept only if its fit error stays within AlignFreeRotation's bounds
/// (else left out). A tilt of 0 always gives a member: AlignFreeRotation's fit. About an axis
/// along the approach the turns spin the grasp about it (the aligned fit is then `fit`).
struct FreeRotationMember {
  double tilt = 0.0;  ///< Signed turn from the aligned orientation, rad.
  IsfResult fit;
};
absl::StatusOr<std::vector<FreeRotationMember>> TurnAboutFreeRotation(
    const GripperModel& gripper, const ScenePyramid& scene, const IsfResult& fit,
    const FreeRotation& free, const Eigen::Vector3d& preferred_approach_C,
    const std::vector<double>& tilts_rad, const IsfOptions& isf = {},
    const FreeRotationOptions& options = {});

}  // namespace fitgrasp
