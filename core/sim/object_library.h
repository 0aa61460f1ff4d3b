#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// Where a parallel jaw can close on a part: the line through `p_OF` along `axis_O` enters and
/// leaves the part `width` apart (the chord), with flat or round faces at both ends that the
/// fingertips can hold. Frame O (the part's mesh frame), metres.
struct GraspFeature {
  std::string description;                            ///< e.g. "shaft diameter 20 mm".
  Eigen::Vector3d p_OF = Eigen::Vector3d::Zero();     ///< A point inside the feature.
  Eigen::Vector3d axis_O = Eigen::Vector3d::UnitX();  ///< Jaw closing direction, unit.
  double width = 0.0;                                 ///< Jaw width at contact, metres.
};

/// One part of the built-in library: a stable id (also the mesh file stem), a readable name, a
/// category, the feature a 10-30 mm parallel jaw grasps, and the shipped fingertips made for it.
struct LibraryObjectInfo {
  std::string id;        ///< e.g. "shaft_d20_l80"; never changes once released.
  std::string name;      ///< e.g. "plain shaft, 20 mm x 80 mm".
  std::string category;  ///< e.g. "shaft", "nut", "l_profile".
  GraspFeature grasp;
  /// The shipped gripper (folder under grippers/) whose fingertips are shaped for this part, as a
  /// cell would fit them: "default" (10 mm-radius grooves) for round parts lying on their side,
  /// "flat_pad" for parts held by flat sides.
  std::string gripper = "default";
};

/// A library part with its mesh: closed, outward-oriented, in O, metres.
struct LibraryObject {
  LibraryObjectInfo info;
  TriangleMesh mesh;
};

/// Every part of the library, in a fixed order (ids unique). Built once; safe to call from any
/// thread.
const std::vector<LibraryObjectInfo>& ListLibraryObjects();

/// The distinct categories of the library, in first-appearance order.
std::vector<std::string> ListLibraryCategories();

/// Builds part `id` procedurally (deterministic: the same id always gives the same mesh).
/// Errors: kInvalidArgument naming an unknown id.
absl::StatusOr<LibraryObject> MakeLibraryObject(const std::string& id);

}  // namespace fitgrasp
