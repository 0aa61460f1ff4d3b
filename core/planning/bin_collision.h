#pragma once

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Geometry>

#include "core/collision/gripper_collision.h"
#include "core/planning/bin_model.h"
#include "core/planning/grasp_collision_checker.h"

namespace fitgrasp {

/// Options of BinCollisionChecker.
struct BinCollisionOptions {
  /// The walls and rims are tested this much thicker toward the bin's inside and above the rim,
  /// metres: a cell knows its bin's pose to a millimetre or so. The floor is tested where the
  /// model puts it (how close fingertips go to it is the planner's floor clearance). [0, 0.02].
  double wall_clearance = 0.0;
  /// Step of the approach sweep and of the closing jaw, metres (fitgrasp-eval's is 2 mm).
  double sweep_step = 0.002;
};

/// kInvalidArgument naming the bad field.
absl::Status Validate(const BinCollisionOptions& options);

/// The gripper against the bin model as solids: the floor slab and the four walls are FCL boxes
/// in the scene frame C, and each gripper part (finger meshes, palm boxes, wrist cylinders) is
/// tested against them exactly. The scene-point test (SceneCollisionChecker) samples the bin's
/// faces every 3 mm and wants several points inside a part, so a palm corner 0.6 mm into a wall
/// passed it (a grasp the ground-truth check then failed, `collision:palm:bin`).
/// Thread-safe: immutable after Create.
class BinCollisionChecker {
 public:
  /// Errors: kInvalidArgument for a bad bin (Validate(BinModel)) or bad options.
  static absl::StatusOr<BinCollisionChecker> Create(const BinModel& bin,
                                                    const BinCollisionOptions& options = {});

  /// The first hit of the gripper at X_CG: at the fitted `width`; then swept back along −z_G by
  /// `approach_distance` with the jaw at `approach_width`; then closing at X_CG from
  /// `approach_width` toward `width` (fingers only). The verdict names the part and the phase
  /// ("grasp", "approach", "closing"); its point is -1.
  CollisionVerdict Check(const GripperCollisionModel& gripper, const Eigen::Isometry3d& X_CG,
                         double width, double approach_width, double approach_distance) const;

 private:
  BinCollisionChecker() = default;
  // The first part of `gripper` (in `mask`) at (X_CG, width) inside a bin box, or -1.
  int FirstHit(const GripperCollisionModel& gripper, const Eigen::Isometry3d& X_CG, double width,
               unsigned mask) const;

  BinCollisionOptions options_;
  // Floor and walls, frame C (FCL objects, forward-declared in gripper_collision.h).
  std::vector<std::shared_ptr<const fcl::CollisionObjectd>> boxes_;
  // A part whose box lies over the floor inside the walls (x_B, y_B within cavity_half_B_,
  // z_B >= 0), or wholly above the rim (z_B >= rim_z_B_), touches none of them.
  Eigen::Isometry3d X_BC_ = Eigen::Isometry3d::Identity();
  Eigen::Vector2d cavity_half_B_ = Eigen::Vector2d::Zero();
  double rim_z_B_ = 0.0;
};

}  // namespace fitgrasp
