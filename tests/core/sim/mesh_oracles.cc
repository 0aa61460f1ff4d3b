#include "tests/core/sim/mesh_oracles.h"

#include <algorithm>
#include <map>
#include <utility>

namespace fitgrasp::testing {

std::vector<double> LineCrossings(const TriangleMesh& mesh, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& d) {
  std::vector<double> ts;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices.col(t[0]);
    const Eigen::Vector3d e1 = mesh.vertices.col(t[1]) - a;
    const Eigen::Vector3d e2 = mesh.vertices.col(t[2]) - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-18) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    ts.push_back(e2.dot(q) / det);
  }
  std::sort(ts.begin(), ts.end());
  return ts;
}

bool PointInMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.5773, 0.3217, 0.7507).normalized();
  int crossings = 0;
  for (double t : LineCrossings(mesh, p, d)) crossings += t > 0.0 ? 1 : 0;
  return crossings % 2 == 1;
}

bool IsClosedManifold(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : edges) {
    if (count != 1) return false;
    const auto reverse = edges.find({edge.second, edge.first});
    if (reverse == edges.end() || reverse->second != 1) return false;
  }
  return !edges.empty();
}

}  // namespace fitgrasp::testing
