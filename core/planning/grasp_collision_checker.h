#pragma once

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/collision/gripper_collision.h"
#include "core/geometry/point_cloud.h"
#include "core/gripper/gripper_model.h"
#include "core/planning/mesh_volume.h"

namespace fitgrasp {

/// Options of the gripper-vs-scene collision test.
struct CollisionCheckOptions {
  /// The straight approach: the gripper comes in along +z_G from this far back, metres.
  double approach_distance = 0.10;
  /// Fingers approach released by this much per side from the fitted width: opened (at most
  /// d_max) for an external grip, closed (at least d_min) for an internal one.
  double pregrasp_clearance = 0.005;
  /// Intermediate widths checked while the jaw moves from the pre-grasp width to the fit.
  int closing_steps = 2;
  /// A part collides only when at least this many obstacle points are inside it: single
  /// flying pixels (sensor outliers) do not veto a grasp.
  int min_points = 3;
  /// Scene points this close to a contact face are contact, not collision, metres: the larger of
  /// this and the gripper's contact_allowance (the planner raises it to 5x the fit's residual on
  /// noisy clouds).
  double contact_allowance = 0.0;
  /// CheckApproach sweeps the gripper shifted by this much either way across the approach (along
  /// x_G and y_G) as well, metres (0 = only where it is). The planner ranks grasps whose approach
  /// lacks this margin after those that have it (GraspCandidate::clear_approach).
  double approach_margin = 0.003;
};

/// Which part of the gripper hit the scene, and when.
struct CollisionVerdict {
  bool collision_free = true;
  std::string part;   ///< e.g. "finger:left", "palm:body", "wrist:adapter".
  std::string phase;  ///< "grasp" (fitted pose), "approach" (swept), "closing".
  int point = -1;     ///< Index of the obstacle point hit.
};

/// The gripper as solids for collision tests, built once per gripper (thread-safe, immutable):
/// finger bodies (moving with the width), palm and wrist parts, and the contact faces where
/// scene points closer than the gripper's contact_allowance count as contact, not collision.
class GripperCollisionVolume {
 public:
  struct Part {
    std::string name;
    int finger = -1;  ///< 0 or 1 for finger bodies (translated with the width), else -1.
    MeshVolume volume;
    const TriangleMesh* contact = nullptr;  ///< Contact faces (fingers only), at reference width.
  };

  /// Errors: kInvalidArgument when a part mesh cannot be made a volume (or an FCL model).
  static absl::StatusOr<GripperCollisionVolume> Create(const GripperModel& gripper);

  const std::vector<Part>& parts() const { return parts_; }
  const GripperModel& gripper() const { return *gripper_; }
  /// The same parts as exact FCL solids, for tests against models (the bin) rather than points.
  const GripperCollisionModel& solids() const { return *solids_; }

 private:
  GripperCollisionVolume() = default;
  const GripperModel* gripper_ = nullptr;  // Not owned; must outlive this object.
  std::vector<Part> parts_;
  std::shared_ptr<const GripperCollisionModel> solids_;  // Shared by copies (immutable).
};

/// The finger bodies at jaw `width` against obstacle points given in G (a modelled hidden
/// side, say): the first finger holding `needed` of them that lie farther than `allowance` from
/// its contact faces. The verdict names `phase`.
CollisionVerdict CheckFingersAgainst(const GripperCollisionVolume& gripper,
                                     const Eigen::Matrix3Xd& points_G, double width,
                                     double allowance, int needed, const std::string& phase);

/// Obstacle points (scene cloud plus sampled bin surfaces) in the scene frame C, bucketed on a
/// dense grid once per request; thread-safe queries.
class SceneCollisionChecker {
 public:
  /// `points_C`: obstacles, 3xN, metres. `cell`: grid cell, metres.
  explicit SceneCollisionChecker(const Eigen::Matrix3Xd& points_C, double cell = 0.008);

  /// Tests the gripper at pose X_CG and jaw `width`: the fitted pose (contact allowance at the
  /// contact faces), the straight approach swept back along −z_G with opened fingers, and the
  /// closing motion. Returns the first part found holding `min_points` obstacle points.
  CollisionVerdict Check(const GripperCollisionVolume& gripper, const Eigen::Isometry3d& X_CG,
                         double width, const CollisionCheckOptions& options = {}) const;

  /// The approach alone (as Check's "approach" phase: swept back along −z_G with the fingers
  /// opened from `width`), with the gripper shifted by options.approach_margin either way along
  /// x_G and y_G. The unshifted sweep, which Check has done, is not repeated unless the margin is
  /// 0. The verdict's phase is "approach".
  CollisionVerdict CheckApproach(const GripperCollisionVolume& gripper,
                                 const Eigen::Isometry3d& X_CG, double width,
                                 const CollisionCheckOptions& options = {}) const;

  int size() const { return static_cast<int>(points_.cols()); }

 private:
  // Whether `part`, its fingers shifted by dy_open along y_G, swept back along −z_G by
  // `distance` from X_CG, holds `needed` obstacle points (the last one in *point).
  bool ApproachHits(const GripperCollisionVolume::Part& part, const Eigen::Isometry3d& X_CG,
                    double dy_open, double distance, int needed, int* point) const;

  // Calls visit(i) for the obstacle points in the grid cells overlapping `box` (frame C) until
  // `needed` of them returned true; returns whether that many did (the last one in *last).
  template <typename Visit>
  bool CountInBox(const AlignedBox& box, int needed, Visit&& visit, int* last) const;

  Eigen::Matrix3Xd points_;
  AlignedBox bounds_;
  double cell_;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<int> cell_start_;  // CSR: points of cell c are order_[cell_start_[c] .. [c+1]).
  std::vector<int> order_;
};

}  // namespace fitgrasp
