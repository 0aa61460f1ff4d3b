#pragma once

// The bridge from fitgrasp's geometry to FCL 0.7: the one public header of the core that
// includes FCL. fcl::Transform3d is Eigen::Isometry3d, so poses pass through unchanged.

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>

#include "absl/status/statusor.h"
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// FCL's bounding-volume hierarchy of a triangle mesh (oriented boxes + swept spheres).
using FclMesh = fcl::BVHModel<fcl::OBBRSSd>;

/// A BVH of `mesh` in the mesh's own frame, built once and then shared read-only (FCL queries
/// never modify it). FCL tests triangle against triangle, so a mesh-mesh query sees surface
/// intersections, not one solid lying wholly inside another. Errors: kInvalidArgument for an
/// empty mesh, a vertex index out of range or a non-finite vertex.
absl::StatusOr<std::shared_ptr<const FclMesh>> MakeFclMesh(const TriangleMesh& mesh);

/// A collision object of `geometry` at pose X_WO (geometry given in O, the object in W), with its
/// world AABB computed. `geometry` must not be null; FCL keeps a reference to it.
std::unique_ptr<fcl::CollisionObjectd> MakeFclObject(
    std::shared_ptr<const fcl::CollisionGeometryd> geometry, const Eigen::Isometry3d& X_WO);

}  // namespace fitgrasp
