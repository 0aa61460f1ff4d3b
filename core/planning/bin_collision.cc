#include "core/planning/bin_collision.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

#include "core/collision/fcl_mesh.h"
#include "core/collision/sweep_schedule.h"

namespace fitgrasp {

absl::Status Validate(const BinCollisionOptions& options) {
  if (!(options.wall_clearance >= 0.0) || options.wall_clearance > 0.02) {
    return absl::InvalidArgumentError(
        absl::StrCat("bin wall_clearance must be in [0, 0.02] m, got ", options.wall_clearance));
  }
  if (!(options.sweep_step > 0.0) || options.sweep_step > 0.05) {
    return absl::InvalidArgumentError(
        absl::StrCat("bin sweep_step must be in (0, 0.05] m, got ", options.sweep_step));
  }
  return absl::OkStatus();
}

absl::StatusOr<BinCollisionChecker> BinCollisionChecker::Create(
    const BinModel& bin, const BinCollisionOptions& options) {
  if (absl::Status s = Validate(bin); !s.ok()) return s;
  if (absl::Status s = Validate(options); !s.ok()) return s;
  BinCollisionChecker checker;
  checker.options_ = options;
  checker.X_BC_ = bin.X_CB.inverse();
  checker.cavity_half_B_ = 0.5 * bin.inner_size.array() - options.wall_clearance;
  checker.rim_z_B_ = bin.wall_height + options.wall_clearance;
  const double hx = 0.5 * bin.inner_size.x(), hy = 0.5 * bin.inner_size.y();
  const double t = bin.wall_thickness, h = bin.wall_height, f = bin.floor_thickness;
  const double c = options.wall_clearance;
  // A box of `size` centred at `centre` in B.
  auto add = [&](const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
    Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();
    X_BO.translation() = centre;
    checker.boxes_.push_back(
        MakeFclObject(std::make_shared<const fcl::Boxd>(size), bin.X_CB * X_BO));
  };
  // The floor slab under the inner floor (z_B = 0 is its top), as wide as the bin.
  add({2.0 * (hx + t), 2.0 * (hy + t), f}, {0.0, 0.0, -0.5 * f});
  // Walls from the floor's underside to the rim (raised by the clearance), thickened inward.
  const double z0 = -f, z1 = h + c;
  const double thick = t + c;
  for (const double s : {-1.0, 1.0}) {
    // x = ±hx walls, full length in y (they hold the corners).
    add({thick, 2.0 * (hy + t), z1 - z0}, {s * (hx - c + 0.5 * thick), 0.0, 0.5 * (z0 + z1)});
    // y = ±hy walls between them.
    add({2.0 * (hx + t), thick, z1 - z0}, {0.0, s * (hy - c + 0.5 * thick), 0.5 * (z0 + z1)});
  }
  return checker;
}

int BinCollisionChecker::FirstHit(const GripperCollisionModel& gripper,
                                  const Eigen::Isometry3d& X_CG, double width,
                                  unsigned mask) const {
  const Eigen::Isometry3d X_BG = X_BC_ * X_CG;
  bool clear = true;
  for (int part = 0; part < gripper.num_parts() && clear; ++part) {
    if ((MaskOf(gripper.parts()[static_cast<size_t>(part)].kind) & mask) == 0u) continue;
    const auto [min_B, max_B] = gripper.PartAabb(part, X_BG, width);
    const bool inside = min_B.z() >= 0.0 &&
                        (min_B.head<2>().array() >= -cavity_half_B_.array()).all() &&
                        (max_B.head<2>().array() <= cavity_half_B_.array()).all();
    clear = inside || min_B.z() >= rim_z_B_;
  }
  if (clear) return -1;
  int first = -1;
  for (const auto& box : boxes_) {
    const std::vector<int> parts = gripper.CollidingParts(X_CG, width, *box, mask);
    if (!parts.empty() && (first < 0 || parts.front() < first)) first = parts.front();
  }
  return first;
}

CollisionVerdict BinCollisionChecker::Check(const GripperCollisionModel& gripper,
                                            const Eigen::Isometry3d& X_CG, double width,
                                            double approach_width, double approach_distance) const {
  CollisionVerdict verdict;
  auto hit = [&](int part, const char* phase) {
    verdict.collision_free = false;
    verdict.part = gripper.parts()[static_cast<size_t>(part)].name;
    verdict.phase = phase;
    return verdict;
  };
  if (const int part = FirstHit(gripper, X_CG, width, kAllGripperParts); part >= 0) {
    return hit(part, "grasp");
  }
  // Closing starts from the jaw open at the grasp, which the approach (from a step back) has not
  // tested, and ends short of the fitted width (tested first); an internal grip's jaw opens
  // narrower than its width.
  const SweepSchedule sweep =
      MakeSweepSchedule(approach_distance, options_.sweep_step, approach_width, width,
                        approach_width >= width ? 1.0 : -1.0);
  for (const double s : sweep.approach_offsets) {
    const Eigen::Isometry3d X_CGs = X_CG * Eigen::Translation3d(0.0, 0.0, -s);
    if (const int part = FirstHit(gripper, X_CGs, approach_width, kAllGripperParts); part >= 0) {
      return hit(part, "approach");
    }
  }
  for (const double w : sweep.closing_widths) {
    if (const int part = FirstHit(gripper, X_CG, w, kFingerParts); part >= 0) {
      return hit(part, "closing");
    }
  }
  return verdict;
}

}  // namespace fitgrasp
