#pragma once

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// Loads an STL, OBJ or PLY mesh with PCL's polygon-file readers, multiplies coordinates by
/// `unit_scale` (0.001 for millimetre CAD files), fan-triangulates polygons and welds duplicate
/// vertices. Errors: kNotFound (no such file), kInvalidArgument (extension, unparsable file,
/// no triangle, non-finite vertex, bad unit_scale), all naming the file.
absl::StatusOr<TriangleMesh> LoadMesh(const std::string& path, double unit_scale = 1.0);

/// Writes `mesh` as a binary STL (metres). Errors: kInternal when the file cannot be written.
absl::Status SaveMeshStl(const std::string& path, const TriangleMesh& mesh);

}  // namespace fitgrasp
