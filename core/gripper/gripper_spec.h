#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// A box of collision geometry, in the gripper frame G.
struct GripperBox {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< Full edge lengths, metres.
  Eigen::Isometry3d X_GB = Eigen::Isometry3d::Identity();  ///< Box centre and axes in G.
};

/// A cylinder of collision geometry, in G. Its axis is the local z axis, centred at the origin.
struct GripperCylinder {
  std::string name;
  double radius = 0.0;  ///< Metres.
  double length = 0.0;  ///< Metres, along the local z axis.
  Eigen::Isometry3d X_GC = Eigen::Isometry3d::Identity();
};

/// Which way the jaws hold a part.
enum class GripKind {
  kExternal,  ///< Fingers close on the part from outside (contact faces face each other).
  /// Fingers go into a bore and open against its wall (contact faces face away from each other):
  /// rings, nuts, washers, bushings.
  kInternal,
};

/// One finger: its whole body (collision) and its designed contact faces, both in G as drawn at
/// the spec's `reference_width`.
struct FingerSpec {
  std::string name;
  int side = -1;      ///< -1: finger 1 on the -y side; +1: finger 2 on +y.
  TriangleMesh body;  ///< Closed finger body, outward normals.
  /// Designed contact faces, normals pointing out of the finger toward the part: into the grasp
  /// (toward −side·y) for an external grip, away from it (+side·y) for an internal one.
  TriangleMesh contact;
};

/// Everything that describes a customized parallel-jaw gripper, in the gripper frame G:
/// origin midway between the fingertip pads, +y the jaw opening axis, +z the approach direction
/// (out of the palm toward the object), x = y × z. Finger j moves by side_j·(d − d_ref)/2
/// along +y when the jaw width is d. All lengths in metres.
struct GripperSpec {
  std::string name;
  std::string description;
  double min_width = 0.01;        ///< d_min.
  double max_width = 0.03;        ///< d_max.
  double initial_width = 0.02;    ///< d0, ISF's starting width.
  double reference_width = 0.02;  ///< The width at which the finger meshes are drawn.
  /// External: the jaws open for the approach and close to grip. Internal: they close for the
  /// approach (into the bore) and open to grip. Width is the distance between the contact faces
  /// either way.
  GripKind grip = GripKind::kExternal;
  std::array<FingerSpec, 2> fingers;  ///< [0] side −1, [1] side +1.
  std::vector<GripperBox> palm_boxes;
  std::vector<TriangleMesh> palm_meshes;
  std::vector<GripperCylinder> wrist_cylinders;
  /// Pose of the tool flange T in G (the robot moves the flange: X_BT = X_BG · X_GT).
  Eigen::Isometry3d X_GT = Eigen::Isometry3d::Identity();
  double contact_spacing = 0.0015;   ///< Contact-surface sample spacing at pyramid level 0.
  double contact_allowance = 0.001;  ///< Scene points this close to a contact face don't collide.
  /// Planner defaults the fingertip design assumes (`planner:` in the YAML), in file order:
  /// option names as `fitgrasp plan --list-options` prints them; a request's own settings win.
  /// Names and values are checked where they are applied (ApplyGripperPlannerDefaults).
  struct PlannerDefault {
    std::string name;
    double value = 0.0;
    std::string where;  ///< "FILE:LINE:COLUMN" of the entry, for error messages.
  };
  std::vector<PlannerDefault> planner_defaults;
};

}  // namespace fitgrasp
