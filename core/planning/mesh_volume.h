#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/point_cloud.h"
#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// A closed triangle mesh as a solid, with exact point tests by ray parity along +z. Triangles
/// are bucketed on an (x, y) grid so a test only visits the triangles above its cell.
/// Immutable after Create; thread-safe.
class MeshVolume {
 public:
  /// `mesh` must be closed (watertight); `cell` is the bucket size in metres (> 0).
  /// Errors: kInvalidArgument for an empty mesh or bad cell.
  static absl::StatusOr<MeshVolume> Create(const TriangleMesh& mesh, double cell = 0.002);

  /// True when `p` is inside the solid.
  bool Contains(const Eigen::Vector3d& p) const;

  /// True when `p` is inside the solid translated by −s·z for some s in [0, sweep], i.e. the
  /// solid swept back along −z by `sweep` (the space it passes through on a straight approach
  /// along +z) contains `p`.
  bool ContainsSwept(const Eigen::Vector3d& p, double sweep) const;

  /// Unsigned distance from `p` to the mesh surface (brute force over all triangles).
  double SurfaceDistance(const Eigen::Vector3d& p) const;

  const AlignedBox& bounds() const { return bounds_; }
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  MeshVolume() = default;
  // Number of surface crossings of the ray {p + s·z : s in (0, max_s]}.
  int Crossings(const Eigen::Vector3d& p, double max_s) const;

  TriangleMesh mesh_;
  AlignedBox bounds_;
  double cell_ = 0.002;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> buckets_;  // Triangles whose (x, y) box overlaps each cell.
};

/// Unsigned distance from `p` to triangle (a, b, c).
double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace fitgrasp
