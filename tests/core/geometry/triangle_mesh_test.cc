#include "core/geometry/triangle_mesh.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"

namespace fitgrasp {
namespace {

constexpr double kTolerance = 1e-12;

// A triangle soup of `mesh`: every triangle gets its own three vertices (as STL stores them).
TriangleMesh Unshared(const TriangleMesh& mesh) {
  TriangleMesh soup;
  soup.vertices.resize(3, 3 * mesh.num_triangles());
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k)
      soup.vertices.col(3 * t + k) = mesh.vertices.col(mesh.triangles[t][k]);
    soup.triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
  }
  return soup;
}

Eigen::Isometry3d SomePose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  return X;
}

TEST(TriangleMeshTest, NormalAndAreaOfARightTriangle) {
  TriangleMesh mesh;
  mesh.vertices = (Eigen::Matrix3Xd(3, 3) << 0, 2, 0, 0, 0, 3, 0, 0, 0).finished();
  mesh.triangles = {{0, 1, 2}};

  const Eigen::Vector3d n = TriangleNormal(mesh, 0);

  EXPECT_LT((n - Eigen::Vector3d::UnitZ()).norm(), kTolerance);
  EXPECT_NEAR(TriangleArea(mesh, 0), 3.0, kTolerance);
  EXPECT_NEAR(SurfaceArea(mesh), 3.0, kTolerance);
}

TEST(TriangleMeshTest, DegenerateTriangleHasZeroNormalAndArea) {
  TriangleMesh mesh;
  mesh.vertices = (Eigen::Matrix3Xd(3, 3) << 0, 1, 2, 0, 1, 2, 0, 1, 2).finished();
  mesh.triangles = {{0, 1, 2}};

  const Eigen::Vector3d n = TriangleNormal(mesh, 0);

  EXPECT_EQ(n, Eigen::Vector3d::Zero());
  EXPECT_EQ(TriangleArea(mesh, 0), 0.0);
}

TEST(TriangleMeshTest, WeldVerticesMergesRepeatedCorners) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.03, 0.02, 0.01));
  const TriangleMesh soup = Unshared(box);

  const TriangleMesh welded = WeldVertices(soup, 1e-9);

  EXPECT_EQ(soup.num_vertices(), 36);
  EXPECT_EQ(welded.num_vertices(), 8);
  EXPECT_EQ(welded.num_triangles(), 12);
  EXPECT_NEAR(SignedVolume(welded), SignedVolume(box), kTolerance);
}

TEST(TriangleMeshTest, WeldVerticesDropsTrianglesThatCollapse) {
  TriangleMesh mesh;
  mesh.vertices = (Eigen::Matrix3Xd(3, 4) << 0, 1, 0, 1e-12, 0, 0, 1, 0, 0, 0, 0, 0).finished();
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}};  // The second has two vertices 1e-12 apart.

  const TriangleMesh welded = WeldVertices(mesh, 1e-6);

  EXPECT_EQ(welded.num_vertices(), 3);
  ASSERT_EQ(welded.num_triangles(), 1);
  EXPECT_EQ(welded.triangles[0], Eigen::Vector3i(0, 1, 2));
}

TEST(TriangleMeshTest, WeldVerticesKeepsASmallMeshFarFromTheOrigin) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(2.0, -3.0, 5.0);
  const TriangleMesh box = TransformMesh(MakeBoxMesh(Eigen::Vector3d(0.03, 0.02, 0.01)), X);

  // The tolerance LoadMesh uses: 1e-9 of the extent, so coordinate / tolerance is about 1e11.
  const TriangleMesh welded = WeldVertices(Unshared(box), 0.03 * 1e-9);

  EXPECT_EQ(welded.num_vertices(), 8);
  EXPECT_EQ(welded.num_triangles(), 12);
  EXPECT_NEAR(SignedVolume(welded), SignedVolume(box), 1e-9 * SignedVolume(box));
}

TEST(TriangleMeshTest, TransformMeshIsRigid) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.03, 0.02, 0.01));
  const Eigen::Isometry3d X_BA = SomePose();

  const TriangleMesh moved = TransformMesh(box, X_BA);

  ASSERT_EQ(moved.num_vertices(), box.num_vertices());
  EXPECT_EQ(moved.triangles, box.triangles);
  for (int i = 0; i < box.num_vertices(); ++i) {
    EXPECT_LT((moved.vertices.col(i) - X_BA * Eigen::Vector3d(box.vertices.col(i))).norm(),
              kTolerance);
  }
  EXPECT_NEAR(SignedVolume(moved), SignedVolume(box), kTolerance);
  for (int t = 0; t < box.num_triangles(); ++t) {
    EXPECT_LT((TriangleNormal(moved, t) - X_BA.linear() * TriangleNormal(box, t)).norm(), 1e-9);
  }
}

TEST(TriangleMeshTest, FlipWindingNegatesNormalsAndVolume) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.03, 0.02, 0.01));

  const TriangleMesh flipped = FlipWinding(box);

  EXPECT_NEAR(SignedVolume(flipped), -SignedVolume(box), kTolerance);
  for (int t = 0; t < box.num_triangles(); ++t) {
    EXPECT_LT((TriangleNormal(flipped, t) + TriangleNormal(box, t)).norm(), kTolerance);
  }
  EXPECT_EQ(FlipWinding(flipped).triangles, box.triangles);
}

TEST(TriangleMeshTest, AppendMeshShiftsIndicesAndAddsVolumes) {
  TriangleMesh mesh = MakeBoxMesh(Eigen::Vector3d(0.01, 0.01, 0.01));
  const TriangleMesh other =
      TransformMesh(MakeBoxMesh(Eigen::Vector3d(0.02, 0.01, 0.01)), SomePose());

  AppendMesh(other, &mesh);

  EXPECT_EQ(mesh.num_vertices(), 16);
  EXPECT_EQ(mesh.num_triangles(), 24);
  EXPECT_EQ(mesh.triangles[12], other.triangles[0] + Eigen::Vector3i::Constant(8));
  EXPECT_NEAR(SignedVolume(mesh), 1e-6 + 2e-6, 1e-15);
}

TEST(TriangleMeshTest, ScaleMeshScalesVolumeByTheCube) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(30, 20, 10));

  const TriangleMesh scaled = ScaleMesh(box, 0.001);

  EXPECT_NEAR(SignedVolume(scaled), 6000.0 * 1e-9, 1e-18);
  EXPECT_NEAR(SurfaceArea(scaled), SurfaceArea(box) * 1e-6, 1e-15);
}

TEST(TriangleMeshTest, SignedVolumeDoesNotDependOnTheOrigin) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.03, 0.02, 0.01));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);

  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));

    const double volume = SignedVolume(TransformMesh(box, X));

    EXPECT_NEAR(volume, 0.03 * 0.02 * 0.01, 1e-15);
  }
}

}  // namespace
}  // namespace fitgrasp
