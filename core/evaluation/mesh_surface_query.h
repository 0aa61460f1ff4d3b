#pragma once

#include <memory>
#include <optional>

#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// The surface point of a mesh closest to a query point Q, in the mesh's frame M.
struct SurfacePoint {
  /// |Q − closest point|, negative when Q is inside the mesh (sign from the angle-weighted
  /// pseudonormal of the closest feature: exact for a closed, consistently oriented mesh).
  double signed_distance = 0.0;
  Eigen::Vector3d p_MC = Eigen::Vector3d::Zero();  ///< The closest point C.
  /// Unit outward surface normal at C: the face normal inside a face; at an edge or vertex the
  /// direction between Q and C (oriented outward), or the pseudonormal when Q lies on it.
  Eigen::Vector3d n_M = Eigen::Vector3d::UnitZ();
  int triangle = -1;  ///< The triangle C lies on.
};

/// Exact closest-point and signed-distance queries against a triangle mesh (the ground truth of
/// an object or bin), through a bounding-volume tree over its triangles. Immutable after Create;
/// every query is const and thread-safe. Movable, not copyable.
class MeshSurfaceQuery {
 public:
  /// Builds the tree. Errors: kInvalidArgument for an empty mesh, an index out of range or a
  /// non-finite vertex.
  static absl::StatusOr<MeshSurfaceQuery> Create(TriangleMesh mesh_M);

  ~MeshSurfaceQuery();
  MeshSurfaceQuery(MeshSurfaceQuery&&) noexcept;
  MeshSurfaceQuery& operator=(MeshSurfaceQuery&&) noexcept;
  MeshSurfaceQuery(const MeshSurfaceQuery&) = delete;
  MeshSurfaceQuery& operator=(const MeshSurfaceQuery&) = delete;

  /// The closest surface point to p_MQ.
  SurfacePoint Closest(const Eigen::Vector3d& p_MQ) const;

  /// The closest surface point to p_MQ if it is within `max_distance` (m), else nullopt; prunes
  /// the tree by that radius, so it is much faster than Closest for far points.
  std::optional<SurfacePoint> ClosestWithin(const Eigen::Vector3d& p_MQ, double max_distance) const;

  /// True when p_MQ is inside the mesh (signed distance < 0).
  bool Contains(const Eigen::Vector3d& p_MQ) const;

  const TriangleMesh& mesh() const;
  /// Axis-aligned bounds of the mesh in M.
  const Eigen::AlignedBox3d& bounds() const;

 private:
  class Impl;
  explicit MeshSurfaceQuery(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fitgrasp
