#include "core/collision/winding_number.h"

#include <cmath>
#include <numbers>

namespace fitgrasp {

double WindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double solid_angle = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    // Van Oosterom & Strackee (1983): tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + ...).
    const Eigen::Vector3d a = mesh.vertices.col(t.x()) - p;
    const Eigen::Vector3d b = mesh.vertices.col(t.y()) - p;
    const Eigen::Vector3d c = mesh.vertices.col(t.z()) - p;
    const double la = a.norm();
    const double lb = b.norm();
    const double lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    solid_angle += 2.0 * std::atan2(numerator, denominator);
  }
  return solid_angle / (4.0 * std::numbers::pi);
}

}  // namespace fitgrasp
