#pragma once

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <Eigen/Core>

namespace fitgrasp {

/// Options of the force-closure test.
struct ForceClosureOptions {
  /// Coulomb friction coefficient μ (>= 0) between finger and object.
  double friction_coefficient = 0.4;
  /// Edges of the polyhedral cone that linearises each friction cone (3..64). The inscribed
  /// polyhedron under-approximates the cone, so the test stays conservative.
  int cone_edges = 8;
  /// A grasp is force closure when the origin lies inside the hull of the contact wrenches by
  /// more than this margin (the Ferrari–Canny ε, units of the normalised wrenches, >= 0). The
  /// default only absorbs round-off; raise it to demand a robustness margin.
  double min_epsilon = 1e-6;
};

/// Checks `options` (kInvalidArgument naming the field).
absl::Status Validate(const ForceClosureOptions& options);

/// Verdict of the force-closure test.
struct ForceClosureResult {
  bool force_closure = false;
  /// Ferrari–Canny ε (L1 variant): the radius of the largest origin-centred ball inside the
  /// convex hull of the contact wrenches, each friction-cone edge carrying a unit normal force;
  /// <= 0 when the origin is not strictly inside (then reported as 0).
  double epsilon = 0.0;
  int rank = 0;          ///< Rank of the wrench set (6 is needed for closure).
  int num_wrenches = 0;  ///< Contacts × cone edges.
};

/// Force closure of a set of frictional point contacts on one rigid object, all in frame W:
/// contact points p_WC (3xN), unit outward object normals n_W (3xN; the finger pushes along −n),
/// torques taken about p_Wo (the object's centre of mass) and divided by `torque_length` (> 0,
/// m; the object's radius about p_Wo makes forces and torques comparable). Builds the 6-D
/// wrenches of every cone edge and tests with qhull whether the origin is strictly inside their
/// convex hull. Errors: kInvalidArgument for mismatched sizes, non-finite input, bad options or
/// torque_length; kInternal when qhull fails on a full-rank set.
absl::StatusOr<ForceClosureResult> EvaluateForceClosure(const Eigen::Matrix3Xd& p_WC,
                                                        const Eigen::Matrix3Xd& n_W,
                                                        const Eigen::Vector3d& p_Wo,
                                                        double torque_length,
                                                        const ForceClosureOptions& options = {});

}  // namespace fitgrasp
