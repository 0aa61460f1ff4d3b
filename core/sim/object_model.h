#pragma once

#include <string>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// A part the simulator can drop into a bin: its mesh in its own frame O and how the scene
/// description names it.
struct SimObjectModel {
  std::string name;        ///< Library id, or the user file's stem.
  std::string category;    ///< Library category, or "user".
  std::string library_id;  ///< Library id; empty for a user mesh.
  std::string source;      ///< The user mesh file as given; empty for a library part.
  TriangleMesh mesh;       ///< Frame O, metres.
};

/// The library part `id` (see ListLibraryObjects). Errors: kInvalidArgument for an unknown id.
absl::StatusOr<SimObjectModel> LibraryObjectModel(const std::string& id);

/// A user's STL/OBJ/PLY part: coordinates multiplied by `unit_scale` (0.001 for millimetre CAD
/// files), the winding flipped when the mesh encloses a negative volume. Errors: kNotFound (no such
/// file), kInvalidArgument (unreadable file, bad unit_scale, a part smaller than 1 mm or larger
/// than 2 m after scaling), naming the file.
absl::StatusOr<SimObjectModel> LoadUserObjectModel(const std::string& path,
                                                   double unit_scale = 1.0);

/// Centre of mass of `mesh` as a uniform solid (closed meshes), or the area-weighted surface
/// centroid when the mesh encloses (almost) no volume. Same frame as the mesh.
Eigen::Vector3d MeshCentroid(const TriangleMesh& mesh);

}  // namespace fitgrasp
