#include "core/geometry/triangle_mesh.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace fitgrasp {

Eigen::Vector3d TriangleNormal(const TriangleMesh& mesh, int t) {
  const Eigen::Vector3i& f = mesh.triangles[t];
  const Eigen::Vector3d a = mesh.vertices.col(f[0]);
  const Eigen::Vector3d n = (mesh.vertices.col(f[1]) - a).cross(mesh.vertices.col(f[2]) - a);
  const double norm = n.norm();
  return norm > 0.0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
}

double TriangleArea(const TriangleMesh& mesh, int t) {
  const Eigen::Vector3i& f = mesh.triangles[t];
  const Eigen::Vector3d a = mesh.vertices.col(f[0]);
  return 0.5 * (mesh.vertices.col(f[1]) - a).cross(mesh.vertices.col(f[2]) - a).norm();
}

double SurfaceArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) area += TriangleArea(mesh, t);
  return area;
}

double SignedVolume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices.col(f[0]);
    const Eigen::Vector3d b = mesh.vertices.col(f[1]);
    const Eigen::Vector3d c = mesh.vertices.col(f[2]);
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X_BA) {
  TriangleMesh out = mesh;
  out.vertices = (X_BA.linear() * mesh.vertices).colwise() + X_BA.translation();
  return out;
}

void AppendMesh(const TriangleMesh& other, TriangleMesh* mesh) {
  const int offset = mesh->num_vertices();
  mesh->vertices.conservativeResize(3, offset + other.num_vertices());
  mesh->vertices.rightCols(other.num_vertices()) = other.vertices;
  mesh->triangles.reserve(mesh->triangles.size() + other.triangles.size());
  for (const Eigen::Vector3i& f : other.triangles) {
    mesh->triangles.push_back(f + Eigen::Vector3i::Constant(offset));
  }
}

TriangleMesh ScaleMesh(const TriangleMesh& mesh, double scale) {
  TriangleMesh out = mesh;
  out.vertices *= scale;
  return out;
}

TriangleMesh WeldVertices(const TriangleMesh& mesh, double tolerance) {
  // Hash on a grid of cell `tolerance`; vertices in the same cell are merged (a conservative,
  // order-stable weld: two vertices within tolerance across a cell boundary stay separate).
  // 64-bit cell keys: LoadMesh welds at 1e-9 of the extent, so a part a few extents away from
  // its origin has coordinate / tolerance beyond the int range.
  using Key = Eigen::Matrix<int64_t, 3, 1>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return (static_cast<size_t>(k[0]) * 73856093u) ^ (static_cast<size_t>(k[1]) * 19349663u) ^
             (static_cast<size_t>(k[2]) * 83492791u);
    }
  };
  std::unordered_map<Key, int, KeyHash> cell_to_vertex;
  std::vector<int> remap(mesh.num_vertices());
  Eigen::Matrix3Xd vertices(3, mesh.num_vertices());
  int count = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.col(v);
    const Key key((p / tolerance).array().round().cast<int64_t>());
    auto [it, inserted] = cell_to_vertex.try_emplace(key, count);
    if (inserted) vertices.col(count++) = p;
    remap[v] = it->second;
  }
  TriangleMesh out;
  out.vertices = vertices.leftCols(count);
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2]) out.triangles.push_back(g);
  }
  return out;
}

TriangleMesh FlipWinding(const TriangleMesh& mesh) {
  TriangleMesh out = mesh;
  for (Eigen::Vector3i& f : out.triangles) std::swap(f[1], f[2]);
  return out;
}

}  // namespace fitgrasp
