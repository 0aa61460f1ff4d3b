#pragma once

// Brute-force geometric oracles for the simulator tests: no BVH, no rasterizer, just loops.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp::testing {

/// Parameters t of every crossing of the line p + t·d with `mesh` (Möller–Trumbore), sorted.
std::vector<double> LineCrossings(const TriangleMesh& mesh, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& d);

/// True when `p` is inside the closed `mesh` (odd crossings of a ray in a fixed skew direction).
bool PointInMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p);

/// True when every directed edge of `mesh` appears once and its reverse once: closed, manifold
/// and consistently oriented.
bool IsClosedManifold(const TriangleMesh& mesh);

}  // namespace fitgrasp::testing
