#include "core/collision/fcl_mesh.h"

#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"

#include "core/common/status_macros.h"

namespace fitgrasp {

absl::StatusOr<std::shared_ptr<const FclMesh>> MakeFclMesh(const TriangleMesh& mesh) {
  if (mesh.empty()) return absl::InvalidArgumentError("cannot build a BVH of an empty mesh");
  if (!mesh.vertices.allFinite()) {
    return absl::InvalidArgumentError("cannot build a BVH of a mesh with a non-finite vertex");
  }
  std::vector<fcl::Vector3d> vertices(mesh.vertices.cols());
  for (int i = 0; i < mesh.num_vertices(); ++i) vertices[i] = mesh.vertices.col(i);
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    if ((tri.array() < 0).any() || (tri.array() >= mesh.num_vertices()).any()) {
      return absl::InvalidArgumentError(
          absl::StrCat("triangle ", t, " indexes a vertex out of range [0, ", mesh.num_vertices(),
                       "): (", tri.x(), ", ", tri.y(), ", ", tri.z(), ")"));
    }
    triangles.emplace_back(tri.x(), tri.y(), tri.z());
  }
  auto bvh = std::make_shared<FclMesh>();
  if (bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size())) !=
          fcl::BVH_OK ||
      bvh->addSubModel(vertices, triangles) != fcl::BVH_OK || bvh->endModel() != fcl::BVH_OK) {
    return absl::InternalError("FCL failed to build the BVH of a mesh");
  }
  bvh->computeLocalAABB();
  return std::shared_ptr<const FclMesh>(std::move(bvh));
}

std::unique_ptr<fcl::CollisionObjectd> MakeFclObject(
    std::shared_ptr<const fcl::CollisionGeometryd> geometry, const Eigen::Isometry3d& X_WO) {
  FITGRASP_DEMAND(geometry != nullptr);
  // FCL's API takes a non-const pointer but only reads the geometry in collision and distance
  // queries; nothing here or in FCL's query paths modifies it.
  auto object = std::make_unique<fcl::CollisionObjectd>(
      std::const_pointer_cast<fcl::CollisionGeometryd>(std::move(geometry)), X_WO);
  object->computeAABB();
  return object;
}

}  // namespace fitgrasp
