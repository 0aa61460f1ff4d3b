#pragma once

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"
#include "core/gripper/gripper_model.h"

// FCL is only forward-declared here (callers that build obstacles include core/collision/fcl_mesh.h
// or FCL itself): this header stays cheap to include.
namespace fcl {
template <typename S>
class CollisionObject;
using CollisionObjectd = CollisionObject<double>;
}  // namespace fcl

namespace fitgrasp {

/// What a gripper part is: the finger bodies move with the jaw width, the rest is rigid in G.
enum class GripperPartKind { kFinger, kPalm, kWrist };

/// "finger", "palm" or "wrist".
const char* GripperPartKindName(GripperPartKind kind);

/// A set of part kinds, for queries that only need some (e.g. only the fingers move while the
/// jaws close).
enum GripperPartMask : unsigned {
  kFingerParts = 1u << 0,
  kPalmParts = 1u << 1,
  kWristParts = 1u << 2,
  kAllGripperParts = kFingerParts | kPalmParts | kWristParts,
};

/// The mask bit of `kind`.
GripperPartMask MaskOf(GripperPartKind kind);

/// One rigid piece of the gripper's collision geometry.
struct GripperPart {
  GripperPartKind kind = GripperPartKind::kPalm;
  int index = 0;     ///< Finger 0/1 (spec order), or the index among the palm / wrist pieces.
  std::string name;  ///< "finger:left", "palm:body", "palm:mesh_0", "wrist:adapter".
  /// The part's surface in its own frame P (for drawing and point tests): the finger body, the
  /// palm mesh, or a tessellated box / cylinder. FCL uses the exact box and cylinder.
  TriangleMesh mesh_P;
};

/// A reusable FCL model of a gripper's whole collision geometry: the two finger bodies (BVH
/// meshes), the palm boxes (FCL boxes) and meshes (BVH), the wrist cylinders (FCL cylinders).
/// Built once per GripperModel, then posed per query at (X_WG, width): finger j at
/// X_WG · FingerOffset(j, width), everything else at X_WG. "W" is whatever frame the obstacle's
/// transform is given in (world, camera, bin).
///
/// Thread-safety: immutable after Create. Every query is const and safe to call concurrently
/// from many threads on one model: queries never construct fcl::CollisionObject (whose
/// constructor rewrites the shared geometry's local AABB) but call FCL's geometry-level
/// collide(), which only reads. The obstacle passed in must not be modified during the call.
/// Movable, not copyable.
class GripperCollisionModel {
 public:
  /// Builds the FCL geometry of `gripper`'s spec. Errors: kInvalidArgument naming the part for
  /// an empty or non-finite mesh, a box with a non-positive edge or a cylinder with a
  /// non-positive radius or length.
  static absl::StatusOr<GripperCollisionModel> Create(const GripperModel& gripper);

  ~GripperCollisionModel();
  GripperCollisionModel(GripperCollisionModel&&) noexcept;
  GripperCollisionModel& operator=(GripperCollisionModel&&) noexcept;
  GripperCollisionModel(const GripperCollisionModel&) = delete;
  GripperCollisionModel& operator=(const GripperCollisionModel&) = delete;

  /// All parts: fingers first (spec order), then palm boxes, palm meshes, wrist cylinders.
  const std::vector<GripperPart>& parts() const;
  int num_parts() const { return static_cast<int>(parts().size()); }

  /// Pose of part `part`'s frame P in G at jaw width `width` (fingers move, the rest does not).
  Eigen::Isometry3d X_GP(int part, double width) const;

  /// True when any part, with the gripper at X_WG and jaw width `width` (m), intersects `other`
  /// (whose transform is in W). Stops at the first hit. `other` may be any FCL geometry: a BVH
  /// mesh, a primitive, an octree. `other`'s AABB must be current (computeAABB() after its last
  /// setTransform; MakeFclObject does it): parts whose world AABB misses it are skipped.
  bool CollidesWith(const Eigen::Isometry3d& X_WG, double width, const fcl::CollisionObjectd& other,
                    unsigned part_mask = kAllGripperParts) const;

  /// Indices into parts() of every part that intersects `other` (same conventions as
  /// CollidesWith), in parts() order; empty when the gripper is free of it. Only parts whose
  /// kind is in `part_mask` are tested.
  std::vector<int> CollidingParts(const Eigen::Isometry3d& X_WG, double width,
                                  const fcl::CollisionObjectd& other,
                                  unsigned part_mask = kAllGripperParts) const;

  /// Indices of the parts whose solid contains the point p_WQ (boxes and cylinders exactly,
  /// meshes by their winding number). Catches what a surface test cannot see: an obstacle lying
  /// wholly inside a finger body, or a scene point inside the palm.
  std::vector<int> PartsContaining(const Eigen::Isometry3d& X_WG, double width,
                                   const Eigen::Vector3d& p_WQ,
                                   unsigned part_mask = kAllGripperParts) const;

  /// The world AABB (min, max corners) of part `part` at (X_WG, width).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> PartAabb(int part, const Eigen::Isometry3d& X_WG,
                                                       double width) const;

 private:
  // The first part at index >= `first` (in `part_mask`) that collides with `other`, or -1.
  int FirstCollidingPart(const Eigen::Isometry3d& X_WG, double width,
                         const fcl::CollisionObjectd& other, unsigned part_mask, int first) const;
  class Impl;
  explicit GripperCollisionModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fitgrasp
