#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/fitting/correspondence_matcher.h"

namespace fitgrasp {

/// Options of the iterative palm-finger optimisation (ISF-NOTES §3).
struct IpfoOptions {
  /// Weight of the normal-opposition term, metres: E = Σ((p̂−q)·n_q)² + α²Σ(1 + n̂·n_q)².
  double alpha = 0.1;
  /// Stop alternating when |ΔE| <= relative_tolerance · E (or E itself is ~0).
  double relative_tolerance = 1e-4;
  /// At most this many palm+finger rounds (>= 1).
  int max_rounds = 100;
  /// Levenberg damping of the 6×6 palm step, relative to trace/6 of its normal matrix; keeps
  /// directions a flat or cylindrical patch leaves unconstrained from drifting.
  double damping = 1e-6;
  /// Accept a palm step only if it does not raise E, else retry with 10× more damping (each
  /// 3×3 block damped by its trace/3, so frame-invariant; up to 8 tries). Off = plain
  /// Gauss–Newton palm steps.
  bool levenberg_marquardt = true;
  /// Starting damping factor of those retries (0 = undamped Gauss–Newton first).
  double initial_lm_lambda = 0.0;
  /// When false the width stays fixed (finger step skipped): a rigid-gripper fit.
  bool optimize_width = true;
};

/// The IPFO outcome for one set of correspondences.
struct IpfoResult {
  /// Rigid motion to apply to the gripper, in the scene frame: X_CG ← delta_X · X_CG.
  Eigen::Isometry3d delta_X = Eigen::Isometry3d::Identity();
  double delta_width = 0.0;  ///< δd* (the new width is width + delta_width, within range).
  double error = 0.0;        ///< E after the last round, m².
  double point_to_plane_error = 0.0;  ///< Its first term, m².
  int rounds = 0;
};

/// Minimises E over the palm pose and the jaw width for fixed correspondences `c` (problem 2):
/// alternates the damped, linearised palm step (rotation about the pairs' centroid, exact
/// exponential map) with the closed-form finger step clamped to [min_width, max_width].
/// `jaw_axis_C` is the gripper's +y axis in the scene frame; `width` the current jaw width.
IpfoResult SolveIpfo(const Correspondences& c, const Eigen::Vector3d& jaw_axis_C, double width,
                     double min_width, double max_width, const IpfoOptions& options = {});

/// Gauss–Newton normal equations of the palm step for pairs `c` as they stand, linearised about
/// `centroid`: H (6×6, rotation first) and g, so that H·(r, t) = g is one undamped palm step.
void PalmNormalEquations(const Correspondences& c, double alpha, const Eigen::Vector3d& centroid,
                         Eigen::Matrix<double, 6, 6>* H, Eigen::Matrix<double, 6, 1>* g);

/// E and its point-to-plane term for pairs `c` as they stand.
double FittingError(const Correspondences& c, double alpha, double* point_to_plane = nullptr);

}  // namespace fitgrasp
