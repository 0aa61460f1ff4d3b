#include "core/evaluation/mesh_surface_query.h"

#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

constexpr double kDistanceTolerance = 1e-12;  // m

// Brute-force oracle: the smallest distance from p to any triangle, by dense barycentric search
// refined with the exact formula (closest point of each triangle by projection and clamping).
double BruteForceDistance(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles[t].x());
    const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles[t].y());
    const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles[t].z());
    // Minimise over the triangle with a fine grid plus its edges' exact closest points.
    auto segment = [&p](const Eigen::Vector3d& s, const Eigen::Vector3d& e) {
      const double u = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
      return (s + u * (e - s) - p).norm();
    };
    best = std::min({best, segment(a, b), segment(b, c), segment(c, a)});
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d q = p - n * n.dot(p - a);
    const double area = (b - a).cross(c - a).dot(n);
    const double wa = (b - q).cross(c - q).dot(n) / area;
    const double wb = (c - q).cross(a - q).dot(n) / area;
    if (wa >= 0 && wb >= 0 && wa + wb <= 1) best = std::min(best, (q - p).norm());
  }
  return best;
}

TEST(MeshSurfaceQueryTest, DistanceMatchesBruteForceOnACylinder) {
  const TriangleMesh mesh = testing::CylinderAlongX(0.01, 0.06, 24);
  const auto query = MeshSurfaceQuery::Create(mesh);
  ASSERT_TRUE(query.ok()) << query.status();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.05, 0.05);

  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const SurfacePoint s = query->Closest(p);

    EXPECT_NEAR(std::abs(s.signed_distance), BruteForceDistance(mesh, p), kDistanceTolerance);
    EXPECT_NEAR((s.p_MC - p).norm(), std::abs(s.signed_distance), kDistanceTolerance);
  }
}

TEST(MeshSurfaceQueryTest, SignIsNegativeExactlyInsideABox) {
  const auto query = MeshSurfaceQuery::Create(MakeBoxMesh({0.02, 0.04, 0.06}));
  ASSERT_TRUE(query.ok()) << query.status();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.05, 0.05);

  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const bool inside = std::abs(p.x()) < 0.01 && std::abs(p.y()) < 0.02 && std::abs(p.z()) < 0.03;

    EXPECT_EQ(query->Contains(p), inside) << p.transpose();
  }
}

TEST(MeshSurfaceQueryTest, NormalPointsOutOfTheFaceAndFromEdgesTowardThePoint) {
  const auto query = MeshSurfaceQuery::Create(MakeBoxMesh({0.02, 0.02, 0.02}));
  ASSERT_TRUE(query.ok()) << query.status();

  const SurfacePoint face = query->Closest({0.0, 0.0, 0.03});
  const SurfacePoint edge = query->Closest({0.02, 0.0, 0.02});
  const SurfacePoint inside = query->Closest({0.0, 0.0, 0.008});

  EXPECT_NEAR((face.n_M - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((edge.n_M - Eigen::Vector3d(1, 0, 1).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(inside.signed_distance, -0.002, kDistanceTolerance);
  EXPECT_NEAR((inside.n_M - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(MeshSurfaceQueryTest, ClosestWithinIgnoresFarPoints) {
  const auto query = MeshSurfaceQuery::Create(MakeBoxMesh({0.02, 0.02, 0.02}));
  ASSERT_TRUE(query.ok()) << query.status();

  const auto far = query->ClosestWithin({0.0, 0.0, 0.05}, 0.01);
  const auto near = query->ClosestWithin({0.0, 0.0, 0.015}, 0.01);

  EXPECT_FALSE(far.has_value());
  ASSERT_TRUE(near.has_value());
  EXPECT_NEAR(near->signed_distance, 0.005, kDistanceTolerance);
}

TEST(MeshSurfaceQueryTest, RejectsAnEmptyMesh) {
  const auto query = MeshSurfaceQuery::Create(TriangleMesh{});

  EXPECT_EQ(query.status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace fitgrasp
