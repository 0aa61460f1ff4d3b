#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fitgrasp {

/// A triangle soup with shared vertices, in one frame, metres. Triangles are counter-clockwise
/// seen from outside (right-hand rule gives the outward normal).
struct TriangleMesh {
  Eigen::Matrix3Xd vertices;               ///< One vertex per column.
  std::vector<Eigen::Vector3i> triangles;  ///< Vertex indices.

  int num_vertices() const { return static_cast<int>(vertices.cols()); }
  int num_triangles() const { return static_cast<int>(triangles.size()); }
  bool empty() const { return triangles.empty(); }
};

/// Unit outward normal of triangle `t` (zero for a degenerate triangle).
Eigen::Vector3d TriangleNormal(const TriangleMesh& mesh, int t);

/// Area of triangle `t`, m^2.
double TriangleArea(const TriangleMesh& mesh, int t);

/// Total surface area, m^2.
double SurfaceArea(const TriangleMesh& mesh);

/// Signed enclosed volume (positive for a closed, outward-oriented mesh), m^3.
double SignedVolume(const TriangleMesh& mesh);

/// `mesh` with every vertex mapped by `X_BA` (mesh given in frame A, result in B).
TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X_BA);

/// Appends `other` to `mesh` (vertex indices shifted).
void AppendMesh(const TriangleMesh& other, TriangleMesh* mesh);

/// Uniform scale about the origin (e.g. 0.001 for a millimetre CAD file).
TriangleMesh ScaleMesh(const TriangleMesh& mesh, double scale);

/// Merges vertices closer than `tolerance` (STL files repeat every vertex per facet).
TriangleMesh WeldVertices(const TriangleMesh& mesh, double tolerance);

/// Reverses the winding of every triangle (flips all normals).
TriangleMesh FlipWinding(const TriangleMesh& mesh);

}  // namespace fitgrasp
