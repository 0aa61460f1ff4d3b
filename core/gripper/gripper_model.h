#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"
#include "core/gripper/gripper_spec.h"

namespace fitgrasp {

/// Contact-surface samples of both fingers at one pyramid level, at the reference width, in G.
struct ContactSamples {
  Eigen::Matrix3Xd p_GP;  ///< Sample positions.
  Eigen::Matrix3Xd n_G;   ///< Unit normals toward the part (into the grasp; out, gripping inside).
  Eigen::VectorXd side;   ///< −1 or +1 per sample: which finger it belongs to.
  int count(int finger_side) const {
    return static_cast<int>((side.array() == finger_side).count());
  }
  int size() const { return static_cast<int>(p_GP.cols()); }
};

/// Options for building a GripperModel.
struct GripperModelOptions {
  int pyramid_levels = 4;      ///< Levels of contact samples (Alg. 1's L), 1..8.
  uint64_t sampling_seed = 7;  ///< Seed of the contact-surface sampling.
};

/// A gripper ready for planning: the spec plus contact samples for every pyramid level, built
/// once at load. Level l keeps about 1/2^l of the level-0 samples (voxel × 2^(l/2)), both fingers
/// thinned alike. Immutable after Create; safe to share between threads.
class GripperModel {
 public:
  /// Validates `spec` and samples the contact faces. Errors (kInvalidArgument) name the field:
  /// width range (0 < d_min <= d0 <= d_max), empty meshes, contact normals that point away from
  /// the grasp, too few samples, bad options.
  static absl::StatusOr<GripperModel> Create(GripperSpec spec,
                                             const GripperModelOptions& options = {});

  const GripperSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }
  double min_width() const { return spec_.min_width; }
  double max_width() const { return spec_.max_width; }
  double initial_width() const { return spec_.initial_width; }
  GripKind grip() const { return spec_.grip; }
  /// +1 when opening the jaws takes the contact faces off the part (an external grip), −1 when
  /// closing them does (internal).
  double release_sign() const { return spec_.grip == GripKind::kInternal ? -1.0 : 1.0; }
  /// The jaw width for the approach to a grasp at `width`: released by `clearance` per side
  /// (opened for an external grip, closed for an internal one), within [d_min, d_max].
  double ApproachWidth(double width, double clearance) const;
  int num_levels() const { return static_cast<int>(levels_.size()); }
  /// How far the fingertips reach beyond the origin along the approach (+z_G), metres: the
  /// largest z of a finger body vertex.
  double fingertip_extent() const { return fingertip_extent_; }

  /// Contact samples at `level` (0 = finest), at the reference width.
  const ContactSamples& contact_samples(int level) const { return levels_.at(level); }

  /// Positions in G of the level's contact samples at jaw width `width`.
  Eigen::Matrix3Xd ContactPointsAtWidth(int level, double width) const;

  /// Pose in G of finger `index` (0 or 1) at jaw width `width` relative to the reference pose:
  /// a translation along y by side·(width − d_ref)/2.
  Eigen::Isometry3d FingerOffset(int index, double width) const;

  /// One mesh of the whole gripper at `width` in G (fingers, palm, wrist), e.g. for rendering.
  TriangleMesh BodyMeshAtWidth(double width) const;

 private:
  GripperModel() = default;
  GripperSpec spec_;
  std::vector<ContactSamples> levels_;
  double fingertip_extent_ = 0.0;
};

/// A closed box mesh (12 triangles, outward normals) of `box`, in G.
TriangleMesh MeshOfBox(const GripperBox& box);

/// A closed cylinder mesh with `segments` sides of `cylinder`, in G.
TriangleMesh MeshOfCylinder(const GripperCylinder& cylinder, int segments = 24);

}  // namespace fitgrasp
