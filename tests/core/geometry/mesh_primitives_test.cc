#include "core/geometry/mesh_primitives.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/status_matchers.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::StatusIs;

constexpr double kVolumeRelativeTolerance = 1e-9;  // Exact formulas in double precision.

// Every undirected edge of a closed, consistently wound mesh is used once in each direction.
bool IsClosedAndConsistentlyWound(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto twin = directed.find({edge.second, edge.first});
    if (twin == directed.end() || twin->second != 1) return false;
  }
  return true;
}

// An L profile (concave at (0.01, 0.01)), counter-clockwise.
std::vector<Eigen::Vector2d> LOutline() {
  return {{0, 0}, {0.03, 0}, {0.03, 0.01}, {0.01, 0.01}, {0.01, 0.04}, {0, 0.04}};
}

// The shipped default finger's (y, z) outline (tools/make_default_gripper.cc): a back plate and
// a concave cylindrical groove of radius 10 mm, 3 mm deep, cut into the inner face.
std::vector<Eigen::Vector2d> DefaultFingerOutline() {
  constexpr double kRadius = 0.010, kDepth = 0.003, kBack = 0.006, kTipZ = 0.010, kRootZ = -0.045;
  constexpr int kArcSegments = 24;
  const double bottom = 0.010, inner = bottom - kDepth, back = bottom + kBack;
  const double centre = bottom - kRadius;
  const double half_angle = std::acos((inner - centre) / kRadius);
  std::vector<Eigen::Vector2d> outline = {
      {inner, kRootZ}, {back, kRootZ}, {back, kTipZ}, {inner, kTipZ}};
  for (int i = 0; i <= kArcSegments; ++i) {
    const double a = half_angle - 2.0 * half_angle * i / kArcSegments;
    outline.emplace_back(centre + kRadius * std::cos(a), kRadius * std::sin(a));
  }
  return outline;
}

TEST(MeshPrimitivesTest, ExtrudedConcaveLIsClosedWithVolumeAreaTimesLength) {
  const std::vector<Eigen::Vector2d> outline = LOutline();

  const auto prism = ExtrudePolygon(outline, -0.01, 0.015);

  ASSERT_THAT(prism, IsOk());
  EXPECT_TRUE(IsClosedAndConsistentlyWound(*prism));
  const double expected = PolygonArea(outline) * 0.025;
  EXPECT_NEAR(PolygonArea(outline), 0.03 * 0.01 + 0.01 * 0.03, 1e-15);
  EXPECT_NEAR(SignedVolume(*prism), expected, kVolumeRelativeTolerance * expected);
}

TEST(MeshPrimitivesTest, ExtrudedDefaultFingerIsClosedWithVolumeAreaTimesLength) {
  const std::vector<Eigen::Vector2d> outline = DefaultFingerOutline();
  const Eigen::Vector3d u = Eigen::Vector3d::UnitY(), v = Eigen::Vector3d::UnitZ();

  const auto finger = ExtrudePolygon(outline, -0.01, 0.01, u, v);

  ASSERT_THAT(finger, IsOk());
  EXPECT_TRUE(IsClosedAndConsistentlyWound(*finger));
  const double expected = PolygonArea(outline) * 0.02;
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(SignedVolume(*finger), expected, kVolumeRelativeTolerance * expected);
  // (u, v, w) = (y, z, x): the extrusion runs along x from -0.01 to 0.01.
  EXPECT_NEAR(finger->vertices.row(0).minCoeff(), -0.01, 1e-15);
  EXPECT_NEAR(finger->vertices.row(0).maxCoeff(), 0.01, 1e-15);
}

TEST(MeshPrimitivesTest, TriangulationCoversTheConcavePolygonExactly) {
  const std::vector<Eigen::Vector2d> outline = LOutline();

  const auto triangles = TriangulatePolygon(outline);

  ASSERT_THAT(triangles, IsOk());
  ASSERT_EQ(triangles->size(), outline.size() - 2);
  double area = 0.0;
  for (const Eigen::Vector3i& t : *triangles) {
    const double a = PolygonArea({outline[t[0]], outline[t[1]], outline[t[2]]});
    EXPECT_GT(a, 0.0);  // Every ear is counter-clockwise: none folds over a reflex corner.
    area += a;
  }
  EXPECT_NEAR(area, PolygonArea(outline), 1e-15);
}

TEST(MeshPrimitivesTest, TriangulationRejectsClockwiseAndDegeneratePolygons) {
  std::vector<Eigen::Vector2d> clockwise = LOutline();
  std::reverse(clockwise.begin(), clockwise.end());

  const auto result = TriangulatePolygon(clockwise);

  EXPECT_THAT(result, StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(TriangulatePolygon({{0, 0}, {1, 0}}), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(TriangulatePolygon({{0, 0}, {1, 0}, {2, 0}}),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(MeshPrimitivesTest, TriangulationRejectsSelfIntersectingPolygons) {
  // A bow tie (zero net area) and a pentagram (positive net area: its core is wound twice).
  const std::vector<Eigen::Vector2d> bow_tie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  std::vector<Eigen::Vector2d> pentagram;
  for (int i = 0; i < 5; ++i) {
    const double a = std::numbers::pi / 2 + 4.0 * std::numbers::pi * i / 5.0;
    pentagram.emplace_back(std::cos(a), std::sin(a));
  }

  const auto bow_tie_result = TriangulatePolygon(bow_tie);
  const auto pentagram_result = TriangulatePolygon(pentagram);

  EXPECT_GT(PolygonArea(pentagram), 0.0);
  EXPECT_THAT(bow_tie_result, StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(pentagram_result, StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ExtrudePolygon(pentagram, 0.0, 1.0), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(MeshPrimitivesTest, ExtrusionRejectsEmptyLengthAndBadOutlines) {
  const auto flat = ExtrudePolygon(LOutline(), 0.01, 0.01);

  EXPECT_THAT(flat, StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ExtrudePolygon(LOutline(), 0.02, 0.01), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ExtrudePolygon({{0, 0}, {1, 0}}, 0.0, 1.0),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(MeshPrimitivesTest, PolylineStripNormalsPointOutOfACounterClockwisePath) {
  // The right wall of a square walked counter-clockwise: its outward normal is +u.
  const std::vector<Eigen::Vector2d> path = {{1, -1}, {1, 0}, {1, 1}};

  const TriangleMesh strip = ExtrudePolyline(path, 0.0, 2.0);

  ASSERT_EQ(strip.num_triangles(), 4);
  for (int t = 0; t < strip.num_triangles(); ++t) {
    EXPECT_LT((TriangleNormal(strip, t) - Eigen::Vector3d::UnitX()).norm(), 1e-12) << t;
  }
  EXPECT_NEAR(SurfaceArea(strip), 2.0 * 2.0, 1e-12);
}

TEST(MeshPrimitivesTest, RevolvedRingVolumeMatchesTheFacetedAnalyticValue) {
  constexpr double kInner = 0.01, kOuter = 0.02, kHeight = 0.005;
  constexpr int kSegments = 64;
  const std::vector<Eigen::Vector2d> profile = {
      {kInner, 0}, {kOuter, 0}, {kOuter, kHeight}, {kInner, kHeight}};

  const auto ring = RevolveProfile(profile, kSegments);

  ASSERT_THAT(ring, IsOk());
  EXPECT_TRUE(IsClosedAndConsistentlyWound(*ring));
  const double analytic = std::numbers::pi * (kOuter * kOuter - kInner * kInner) * kHeight;
  // Faceting: a regular N-gon inscribed in a circle of radius r has area (N/2) r^2 sin(2 pi/N).
  const double faceted = 0.5 * kSegments * std::sin(2.0 * std::numbers::pi / kSegments) *
                         (kOuter * kOuter - kInner * kInner) * kHeight;
  EXPECT_NEAR(SignedVolume(*ring), faceted, kVolumeRelativeTolerance * faceted);
  EXPECT_NEAR(SignedVolume(*ring), analytic, (1.0 - faceted / analytic) * analytic + 1e-15);
  EXPECT_LT(SignedVolume(*ring), analytic);
}

TEST(MeshPrimitivesTest, RevolvedProfileTouchingTheAxisIsAClosedCylinder) {
  constexpr double kRadius = 0.01, kHeight = 0.03;
  const std::vector<Eigen::Vector2d> profile = {
      {0, 0}, {kRadius, 0}, {kRadius, kHeight}, {0, kHeight}};

  const auto cylinder = RevolveProfile(profile, 32);

  ASSERT_THAT(cylinder, IsOk());
  EXPECT_TRUE(IsClosedAndConsistentlyWound(*cylinder));
  EXPECT_EQ(cylinder->num_vertices(), 2 * 32 + 2);  // Axis points are shared.
  const double faceted = 16.0 * std::sin(2.0 * std::numbers::pi / 32) * kRadius * kRadius * kHeight;
  EXPECT_NEAR(SignedVolume(*cylinder), faceted, kVolumeRelativeTolerance * faceted);
}

TEST(MeshPrimitivesTest, RevolutionRejectsBadProfiles) {
  const std::vector<Eigen::Vector2d> clockwise = {{0.01, 0}, {0.01, 1}, {0.02, 1}, {0.02, 0}};

  const auto result = RevolveProfile(clockwise);

  EXPECT_THAT(result, StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(RevolveProfile({{-0.01, 0}, {0.02, 0}, {0.02, 1}}),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(RevolveProfile({{0.01, 0}, {0.02, 0}}), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(RevolveProfile({{0.01, 0}, {0.02, 0}, {0.02, 1}}, 2),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(MeshPrimitivesTest, BoxMeshIsClosedWithVolumeAndAreaOfItsSize) {
  const Eigen::Vector3d size(0.05, 0.03, 0.02);

  const TriangleMesh box = MakeBoxMesh(size);

  EXPECT_EQ(box.num_triangles(), 12);
  EXPECT_TRUE(IsClosedAndConsistentlyWound(box));
  EXPECT_NEAR(SignedVolume(box), size.prod(), kVolumeRelativeTolerance * size.prod());
  const double area = 2.0 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
  EXPECT_NEAR(SurfaceArea(box), area, kVolumeRelativeTolerance * area);
  EXPECT_TRUE(box.vertices.rowwise().maxCoeff().isApprox(0.5 * size));
  EXPECT_TRUE(box.vertices.rowwise().minCoeff().isApprox(-0.5 * size));
}

TEST(MeshPrimitivesTest, PolygonAreaIsSignedByOrientation) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Eigen::Vector2d> reversed(square.rbegin(), square.rend());

  const double area = PolygonArea(square);

  EXPECT_DOUBLE_EQ(area, 4.0);
  EXPECT_DOUBLE_EQ(PolygonArea(reversed), -4.0);
}

}  // namespace
}  // namespace fitgrasp
