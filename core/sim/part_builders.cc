#include "core/sim/part_builders.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "absl/strings/str_cat.h"

#include "core/geometry/mesh_primitives.h"

namespace fitgrasp {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Adds triangle (a, b, c) unless two of its corners coincide.
void AddTriangle(const std::vector<Eigen::Vector3d>& v, int a, int b, int c,
                 std::vector<Eigen::Vector3i>* triangles) {
  if (a == b || b == c || a == c) return;
  const double area2 = (v[b] - v[a]).cross(v[c] - v[a]).norm();
  if (area2 > 1e-14) triangles->emplace_back(a, b, c);
}

// Quad a-b-c-d (counter-clockwise seen from the side it faces) as two triangles.
void AddQuad(const std::vector<Eigen::Vector3d>& v, int a, int b, int c, int d,
             std::vector<Eigen::Vector3i>* triangles) {
  AddTriangle(v, a, b, c, triangles);
  AddTriangle(v, a, c, d, triangles);
}

absl::Status ValidateSections(const std::vector<StackSection>& sections) {
  if (sections.size() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("a stacked solid needs >= 2 sections, got ", sections.size()));
  }
  const size_t n = sections[0].outer.size();
  const bool hollow = !sections[0].inner.empty();
  if (n < 3) return absl::InvalidArgumentError(absl::StrCat("sections need >= 3 radii, got ", n));
  for (size_t k = 0; k < sections.size(); ++k) {
    const StackSection& s = sections[k];
    if (s.outer.size() != n || (hollow && s.inner.size() != n) || (!hollow && !s.inner.empty())) {
      return absl::InvalidArgumentError(
          absl::StrCat("section ", k, " has ", s.outer.size(), " outer and ", s.inner.size(),
                       " inner radii; expected ", n, " and ", hollow ? n : 0));
    }
    if (k > 0 && s.z < sections[k - 1].z) {
      return absl::InvalidArgumentError(
          absl::StrCat("section ", k, " at z = ", s.z, " is below section ", k - 1));
    }
    for (size_t j = 0; j < n; ++j) {
      if (!(s.outer[j] > 0.0) || (hollow && !(s.inner[j] > 0.0 && s.inner[j] < s.outer[j]))) {
        return absl::InvalidArgumentError(
            absl::StrCat("section ", k, " radius ", j, ": need 0 < inner < outer, got outer ",
                         s.outer[j], hollow ? absl::StrCat(", inner ", s.inner[j]) : ""));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<TriangleMesh> StackSections(const std::vector<StackSection>& sections) {
  if (absl::Status valid = ValidateSections(sections); !valid.ok()) return valid;
  const int n = static_cast<int>(sections[0].outer.size());
  const int m = static_cast<int>(sections.size());
  const bool hollow = !sections[0].inner.empty();
  // Vertices are shared by exact position: a shoulder that keeps the bore (or the outside) radius
  // reuses that ring, so the mesh stays manifold.
  std::vector<Eigen::Vector3d> v;
  std::map<std::array<double, 3>, int> index;
  auto ring = [&](const std::vector<double>& radii, double z) {
    std::vector<int> ids(n);
    for (int j = 0; j < n; ++j) {
      const double a = kTwoPi * j / n;
      const Eigen::Vector3d p(radii[j] * std::cos(a), radii[j] * std::sin(a), z);
      auto [it, inserted] = index.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(v.size()));
      if (inserted) v.push_back(p);
      ids[j] = it->second;
    }
    return ids;
  };
  std::vector<std::vector<int>> outer(m), inner(m);
  for (int k = 0; k < m; ++k) {
    outer[k] = ring(sections[k].outer, sections[k].z);
    if (hollow) inner[k] = ring(sections[k].inner, sections[k].z);
  }
  std::vector<Eigen::Vector3i> t;
  for (int k = 0; k + 1 < m; ++k) {
    for (int j = 0; j < n; ++j) {
      const int i = (j + 1) % n;
      AddQuad(v, outer[k][j], outer[k][i], outer[k + 1][i], outer[k + 1][j], &t);
      if (hollow) AddQuad(v, inner[k][j], inner[k + 1][j], inner[k + 1][i], inner[k][i], &t);
    }
  }
  if (hollow) {
    for (int j = 0; j < n; ++j) {
      const int i = (j + 1) % n;
      AddQuad(v, inner[0][j], inner[0][i], outer[0][i], outer[0][j], &t);
      AddQuad(v, outer[m - 1][j], outer[m - 1][i], inner[m - 1][i], inner[m - 1][j], &t);
    }
  } else {
    const int bottom = static_cast<int>(v.size());
    v.emplace_back(0.0, 0.0, sections[0].z);
    const int top = static_cast<int>(v.size());
    v.emplace_back(0.0, 0.0, sections[m - 1].z);
    for (int j = 0; j < n; ++j) {
      const int i = (j + 1) % n;
      AddTriangle(v, bottom, outer[0][i], outer[0][j], &t);
      AddTriangle(v, top, outer[m - 1][j], outer[m - 1][i], &t);
    }
  }
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) mesh.vertices.col(static_cast<Eigen::Index>(i)) = v[i];
  mesh.triangles = std::move(t);
  return mesh;
}

std::vector<double> CircleRadii(double r, int n) { return std::vector<double>(n, r); }

std::vector<double> PolygonRadii(double across_flats, int sides, int n) {
  const double sector = kTwoPi / sides;
  std::vector<double> radii(n);
  for (int j = 0; j < n; ++j) {
    const double a = kTwoPi * j / n;
    const double off = std::remainder(a, sector);  // Angle from the nearest flat's normal.
    radii[j] = 0.5 * across_flats / std::cos(off);
  }
  return radii;
}

std::vector<double> GearRadii(int teeth, double module, int n) {
  const double tip = 0.5 * module * (teeth + 2.0);
  const double root = 0.5 * module * (teeth - 2.5);
  const double pitch = kTwoPi / teeth;
  std::vector<double> radii(n);
  for (int j = 0; j < n; ++j) {
    // Fraction of the pitch away from the tooth centre, 0..0.5.
    const double f = std::abs(std::remainder(kTwoPi * j / n, pitch)) / pitch;
    constexpr double kTipHalf = 0.13, kRootStart = 0.30;
    const double s = std::clamp((f - kTipHalf) / (kRootStart - kTipHalf), 0.0, 1.0);
    radii[j] = tip + s * (root - tip);
  }
  return radii;
}

std::vector<Eigen::Vector2d> ArcPoints(const Eigen::Vector2d& center, double r, double a0,
                                       double a1, int n) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    points.push_back(center + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

std::vector<Eigen::Vector2d> StrokeOutline(const std::vector<Eigen::Vector2d>& path, double width) {
  const int n = static_cast<int>(path.size());
  std::vector<Eigen::Vector2d> left, right;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d in = i > 0 ? (path[i] - path[i - 1]).normalized().eval()
                                     : (path[1] - path[0]).normalized().eval();
    const Eigen::Vector2d out = i + 1 < n ? (path[i + 1] - path[i]).normalized().eval() : in;
    const Eigen::Vector2d tangent = (in + out).normalized();
    const Eigen::Vector2d normal(-tangent.y(), tangent.x());
    // Mitre: keep the offset curves at width/2 from both adjacent segments.
    const double scale = 0.5 * width / std::max(0.2, normal.dot(Eigen::Vector2d(-in.y(), in.x())));
    left.push_back(path[i] + scale * normal);
    right.push_back(path[i] - scale * normal);
  }
  std::vector<Eigen::Vector2d> outline = right;
  outline.insert(outline.end(), left.rbegin(), left.rend());
  if (PolygonArea(outline) < 0.0) std::reverse(outline.begin(), outline.end());
  return outline;
}

}  // namespace fitgrasp
