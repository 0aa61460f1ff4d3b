#pragma once

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// Generalized winding number of `mesh` at point `p` (both in the mesh's frame): the summed
/// signed solid angle of its triangles over 4π. About 1 inside a closed, outward-oriented mesh,
/// 0 outside, and a smooth in-between value near holes, so `> 0.5` is a robust inside test even
/// for meshes that are not perfectly watertight. O(triangles) per call.
double WindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace fitgrasp
