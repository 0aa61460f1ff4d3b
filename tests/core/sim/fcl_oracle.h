#pragma once

// An independent interpenetration check for placed meshes: FCL triangle-triangle collision per
// pair plus a containment test (a vertex of one mesh inside the other, by ray parity), so a part
// swallowed whole by another is caught too.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp::testing {

/// One rigid body: `mesh` (non-owning) placed at X_WM.
struct PlacedMesh {
  const TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
};

/// Descriptions ("3 x 7: triangles intersect", "2 inside 5") of every interpenetrating pair.
std::vector<std::string> FindInterpenetrations(const std::vector<PlacedMesh>& bodies);

/// Smallest distance from body `i` to any other body (FCL), metres.
double DistanceToOthers(const std::vector<PlacedMesh>& bodies, int i);

}  // namespace fitgrasp::testing
