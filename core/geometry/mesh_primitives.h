#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// A closed prism: the simple polygon `outline` (counter-clockwise in its (u, v) plane, no
/// repeated last vertex) swept along w from `w_min` to `w_max`. Frame: 3-D point =
/// u·axis_u + v·axis_v + w·(axis_u × axis_v); the axes must be orthonormal. Caps are
/// ear-clipped, so concave outlines (grooves, L/U profiles) work. Errors: kInvalidArgument for
/// fewer than 3 vertices, a clockwise or self-intersecting outline, or w_max <= w_min.
absl::StatusOr<TriangleMesh> ExtrudePolygon(
    const std::vector<Eigen::Vector2d>& outline, double w_min, double w_max,
    const Eigen::Vector3d& axis_u = Eigen::Vector3d::UnitX(),
    const Eigen::Vector3d& axis_v = Eigen::Vector3d::UnitY());

/// An open strip: the polyline `path` in (u, v) swept along w. Triangle normals are the path
/// direction turned clockwise (for a path walked counter-clockwise around a solid they point out).
TriangleMesh ExtrudePolyline(const std::vector<Eigen::Vector2d>& path, double w_min, double w_max,
                             const Eigen::Vector3d& axis_u = Eigen::Vector3d::UnitX(),
                             const Eigen::Vector3d& axis_v = Eigen::Vector3d::UnitY());

/// A solid of revolution about +z: the closed profile (r >= 0, z) given counter-clockwise in the
/// (r, z) half-plane, revolved in `segments` steps. Vertices with r = 0 collapse onto the axis.
absl::StatusOr<TriangleMesh> RevolveProfile(const std::vector<Eigen::Vector2d>& profile_rz,
                                            int segments = 48);

/// Ear-clipping triangulation of a simple counter-clockwise polygon: index triples.
/// Errors: kInvalidArgument for fewer than 3 vertices, a clockwise or zero-area outline, two
/// intersecting edges, or when no ear is found.
absl::StatusOr<std::vector<Eigen::Vector3i>> TriangulatePolygon(
    const std::vector<Eigen::Vector2d>& outline);

/// Signed area of a 2-D polygon (> 0 when counter-clockwise).
double PolygonArea(const std::vector<Eigen::Vector2d>& outline);

/// An axis-aligned box centred at the origin with full edge lengths `size`.
TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size);

}  // namespace fitgrasp
