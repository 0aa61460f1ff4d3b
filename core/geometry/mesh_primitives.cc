#include "core/geometry/mesh_primitives.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool InTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  const double d1 = Cross2(b - a, p - a);
  const double d2 = Cross2(c - b, p - b);
  const double d3 = Cross2(a - c, p - c);
  return d1 >= 0 && d2 >= 0 && d3 >= 0;
}

// Whether the closed segments ab and cd share a point (exact orientation tests).
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double d1 = Cross2(b - a, c - a);
  const double d2 = Cross2(b - a, d - a);
  const double d3 = Cross2(d - c, a - c);
  const double d4 = Cross2(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  // Collinear cases: an endpoint lying on the other segment.
  auto on_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                       const Eigen::Vector2d& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(a, b, c)) || (d2 == 0 && on_segment(a, b, d)) ||
         (d3 == 0 && on_segment(c, d, a)) || (d4 == 0 && on_segment(c, d, b));
}

// Whether no two non-adjacent edges of the closed polygon touch (O(n^2); outlines are small).
bool IsSimple(const std::vector<Eigen::Vector2d>& outline) {
  const int n = static_cast<int>(outline.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // Adjacent through the closing edge.
      if (SegmentsIntersect(outline[i], outline[(i + 1) % n], outline[j], outline[(j + 1) % n])) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

double PolygonArea(const std::vector<Eigen::Vector2d>& outline) {
  double area = 0.0;
  for (size_t i = 0; i < outline.size(); ++i) {
    area += Cross2(outline[i], outline[(i + 1) % outline.size()]);
  }
  return 0.5 * area;
}

absl::StatusOr<std::vector<Eigen::Vector3i>> TriangulatePolygon(
    const std::vector<Eigen::Vector2d>& outline) {
  const int n = static_cast<int>(outline.size());
  if (n < 3) return absl::InvalidArgumentError(absl::StrCat("polygon has ", n, " vertices"));
  if (PolygonArea(outline) <= 0.0) {
    return absl::InvalidArgumentError("polygon is clockwise or has zero area");
  }
  // Ear clipping also "succeeds" on some self-intersecting outlines (a pentagram), giving caps
  // that do not match the sides: reject them up front.
  if (!IsSimple(outline)) {
    return absl::InvalidArgumentError("polygon is not simple: two of its edges intersect");
  }
  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i) remaining[i] = i;
  std::vector<Eigen::Vector3i> triangles;
  int guard = 0;
  while (remaining.size() > 3) {
    const int m = static_cast<int>(remaining.size());
    bool clipped = false;
    for (int i = 0; i < m; ++i) {
      const int ia = remaining[(i + m - 1) % m];
      const int ib = remaining[i];
      const int ic = remaining[(i + 1) % m];
      const Eigen::Vector2d& a = outline[ia];
      const Eigen::Vector2d& b = outline[ib];
      const Eigen::Vector2d& c = outline[ic];
      if (Cross2(b - a, c - b) <= 1e-15) continue;  // Reflex or collinear: not an ear.
      bool empty = true;
      for (int j = 0; j < m && empty; ++j) {
        const int k = remaining[j];
        if (k == ia || k == ib || k == ic) continue;
        if (InTriangle(outline[k], a, b, c)) empty = false;
      }
      if (!empty) continue;
      triangles.emplace_back(ia, ib, ic);
      remaining.erase(remaining.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped || ++guard > 4 * n) {
      return absl::InvalidArgumentError("polygon is not simple: ear clipping found no ear");
    }
  }
  triangles.emplace_back(remaining[0], remaining[1], remaining[2]);
  return triangles;
}

absl::StatusOr<TriangleMesh> ExtrudePolygon(const std::vector<Eigen::Vector2d>& outline,
                                            double w_min, double w_max,
                                            const Eigen::Vector3d& axis_u,
                                            const Eigen::Vector3d& axis_v) {
  if (!(w_max > w_min)) {
    return absl::InvalidArgumentError(
        absl::StrCat("extrusion needs w_max > w_min, got ", w_min, " .. ", w_max));
  }
  auto caps = TriangulatePolygon(outline);
  if (!caps.ok()) return caps.status();
  const Eigen::Vector3d axis_w = axis_u.cross(axis_v);
  const int n = static_cast<int>(outline.size());
  TriangleMesh mesh;
  mesh.vertices.resize(3, 2 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = outline[i].x() * axis_u + outline[i].y() * axis_v;
    mesh.vertices.col(i) = p + w_min * axis_w;
    mesh.vertices.col(n + i) = p + w_max * axis_w;
  }
  for (const Eigen::Vector3i& t : *caps) {
    mesh.triangles.emplace_back(n + t[0], n + t[1], n + t[2]);  // Top: normal +w.
    mesh.triangles.emplace_back(t[0], t[2], t[1]);              // Bottom: normal -w.
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(i, j, n + j);
    mesh.triangles.emplace_back(i, n + j, n + i);
  }
  return mesh;
}

TriangleMesh ExtrudePolyline(const std::vector<Eigen::Vector2d>& path, double w_min, double w_max,
                             const Eigen::Vector3d& axis_u, const Eigen::Vector3d& axis_v) {
  const Eigen::Vector3d axis_w = axis_u.cross(axis_v);
  const int n = static_cast<int>(path.size());
  TriangleMesh mesh;
  mesh.vertices.resize(3, 2 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = path[i].x() * axis_u + path[i].y() * axis_v;
    mesh.vertices.col(i) = p + w_min * axis_w;
    mesh.vertices.col(n + i) = p + w_max * axis_w;
  }
  for (int i = 0; i + 1 < n; ++i) {
    mesh.triangles.emplace_back(i, i + 1, n + i + 1);
    mesh.triangles.emplace_back(i, n + i + 1, n + i);
  }
  return mesh;
}

absl::StatusOr<TriangleMesh> RevolveProfile(const std::vector<Eigen::Vector2d>& profile_rz,
                                            int segments) {
  const int n = static_cast<int>(profile_rz.size());
  if (n < 3 || segments < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("revolution needs >= 3 profile points and >= 3 "
                     "segments, got ",
                     n, " and ", segments));
  }
  if (PolygonArea(profile_rz) <= 0.0) {
    return absl::InvalidArgumentError("revolution profile must be counter-clockwise in (r, z)");
  }
  for (const Eigen::Vector2d& p : profile_rz) {
    if (p.x() < 0.0) return absl::InvalidArgumentError("revolution profile has r < 0");
  }
  // Vertex (i, s): profile point i at angle s; points on the axis get one shared vertex.
  TriangleMesh mesh;
  std::vector<std::vector<int>> id(n, std::vector<int>(segments));
  std::vector<Eigen::Vector3d> vertices;
  for (int i = 0; i < n; ++i) {
    const double r = profile_rz[i].x();
    const double z = profile_rz[i].y();
    if (r <= 1e-12) {
      const int v = static_cast<int>(vertices.size());
      vertices.emplace_back(0.0, 0.0, z);
      for (int s = 0; s < segments; ++s) id[i][s] = v;
      continue;
    }
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * std::numbers::pi * s / segments;
      id[i][s] = static_cast<int>(vertices.size());
      vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  mesh.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (size_t v = 0; v < vertices.size(); ++v)
    mesh.vertices.col(static_cast<Eigen::Index>(v)) = vertices[v];
  // Quad (i, s)-(i, t)-(j, t)-(j, s) of a counter-clockwise (r, z) profile: (a, b, c) faces out.
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    for (int s = 0; s < segments; ++s) {
      const int t = (s + 1) % segments;
      const int a = id[i][s], b = id[i][t], c = id[j][t], d = id[j][s];
      if (a != b && b != c && a != c) mesh.triangles.emplace_back(a, b, c);
      if (a != c && c != d && a != d) mesh.triangles.emplace_back(a, c, d);
    }
  }
  return mesh;
}

TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.col(i) =
        Eigen::Vector3d((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5)
            .cwiseProduct(size);
  }
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

}  // namespace fitgrasp
