#include "core/planning/mesh_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

// Tiny fixed offset of every ray in (x, y): a ray exactly through a shared edge or vertex would
// be counted twice or not at all; no mesh of ours has features aligned to 1e-9 m oddments.
constexpr double kRayDx = 1.2345678e-9;
constexpr double kRayDy = 2.3456789e-9;

}  // namespace

absl::StatusOr<MeshVolume> MeshVolume::Create(const TriangleMesh& mesh, double cell) {
  if (mesh.empty()) return absl::InvalidArgumentError("mesh volume needs a non-empty mesh");
  if (!(cell > 0.0)) return absl::InvalidArgumentError(absl::StrCat("bad bucket cell ", cell));
  MeshVolume v;
  v.mesh_ = mesh;
  v.bounds_ = BoundingBox(mesh.vertices);
  v.cell_ = cell;
  const Eigen::Vector3d extent = v.bounds_.Extent();
  v.nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell)));
  v.ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell)));
  if (static_cast<int64_t>(v.nx_) * v.ny_ > 4'000'000) {
    return absl::InvalidArgumentError(absl::StrCat("mesh volume too large for bucket cell ", cell,
                                                   " m (extent ", extent.x(), " x ", extent.y(),
                                                   " m)"));
  }
  v.buckets_.resize(static_cast<size_t>(v.nx_) * static_cast<size_t>(v.ny_));
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    Eigen::Vector2d lo = mesh.vertices.col(f[0]).head<2>();
    Eigen::Vector2d hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertices.col(f[k]).head<2>());
      hi = hi.cwiseMax(mesh.vertices.col(f[k]).head<2>());
    }
    const int x0 = std::clamp(static_cast<int>((lo.x() - v.bounds_.min.x()) / cell), 0, v.nx_ - 1);
    const int x1 = std::clamp(static_cast<int>((hi.x() - v.bounds_.min.x()) / cell), 0, v.nx_ - 1);
    const int y0 = std::clamp(static_cast<int>((lo.y() - v.bounds_.min.y()) / cell), 0, v.ny_ - 1);
    const int y1 = std::clamp(static_cast<int>((hi.y() - v.bounds_.min.y()) / cell), 0, v.ny_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) v.buckets_[static_cast<size_t>(y * v.nx_ + x)].push_back(t);
    }
  }
  return v;
}

int MeshVolume::Crossings(const Eigen::Vector3d& p, double max_s) const {
  const double px = p.x() + kRayDx;
  const double py = p.y() + kRayDy;
  if (px < bounds_.min.x() || px > bounds_.max.x() || py < bounds_.min.y() ||
      py > bounds_.max.y() || p.z() > bounds_.max.z()) {
    return 0;
  }
  const int cx = std::clamp(static_cast<int>((px - bounds_.min.x()) / cell_), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>((py - bounds_.min.y()) / cell_), 0, ny_ - 1);
  int crossings = 0;
  for (const int t : buckets_[static_cast<size_t>(cy * nx_ + cx)]) {
    const Eigen::Vector3i& f = mesh_.triangles[t];
    const Eigen::Vector3d a = mesh_.vertices.col(f[0]);
    const Eigen::Vector3d b = mesh_.vertices.col(f[1]);
    const Eigen::Vector3d c = mesh_.vertices.col(f[2]);
    // 2-D barycentric test of (px, py) in the triangle's (x, y) projection.
    const double d = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
    if (d == 0.0) continue;  // Vertical triangle: parallel to the ray.
    const double u = ((b.y() - c.y()) * (px - c.x()) + (c.x() - b.x()) * (py - c.y())) / d;
    const double w = ((c.y() - a.y()) * (px - c.x()) + (a.x() - c.x()) * (py - c.y())) / d;
    if (u < 0.0 || w < 0.0 || u + w > 1.0) continue;
    const double z = u * a.z() + w * b.z() + (1.0 - u - w) * c.z();
    if (z > p.z() && z <= p.z() + max_s) ++crossings;
  }
  return crossings;
}

bool MeshVolume::Contains(const Eigen::Vector3d& p) const {
  return (Crossings(p, std::numeric_limits<double>::infinity()) & 1) == 1;
}

bool MeshVolume::ContainsSwept(const Eigen::Vector3d& p, double sweep) const {
  if (Contains(p)) return true;
  return sweep > 0.0 && Crossings(p, sweep) > 0;
}

double MeshVolume::SurfaceDistance(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& f : mesh_.triangles) {
    best =
        std::min(best, PointTriangleDistance(p, mesh_.vertices.col(f[0]), mesh_.vertices.col(f[1]),
                                             mesh_.vertices.col(f[2])));
  }
  return best;
}

double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

}  // namespace fitgrasp
