#include "core/geometry/mesh_sampling.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
#include "core/geometry/nearest_neighbor_index.h"
#include "tests/testing/status_matchers.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr double kEdge = 0.05;      // m: the test cube.
constexpr double kSpacing = 0.002;  // m: 25 cells per edge, faces mid-cell of the voxel grid.
constexpr double kOnSurfaceTolerance = 1e-12;  // m: samples are convex combinations of vertices.
constexpr double kNormalTolerance = 1e-12;

TriangleMesh Cube() { return MakeBoxMesh(Eigen::Vector3d::Constant(kEdge)); }

// Index of the face axis a cube sample lies on (its largest |coordinate|).
int FaceAxis(const Eigen::Vector3d& p) {
  int axis = 0;
  p.cwiseAbs().maxCoeff(&axis);
  return axis;
}

TEST(MeshSamplingTest, SampleCountIsAreaOverSpacingSquared) {
  const TriangleMesh cube = Cube();

  const auto samples = SampleMeshSurface(cube, {.spacing = kSpacing});

  ASSERT_THAT(samples, IsOk());
  // One sample per occupied voxel of edge `spacing`. The voxels a closed box touches number
  // (n+1)^3 - (n-1)^3 = 6n^2 + 2 for n = edge/spacing, i.e. area/spacing^2; border voxels only
  // partly covered by the surface may stay empty (P = exp(-6 * covered fraction) with the default
  // oversampling of 6), which costs a few per cent at most. 10 % leaves room for that.
  constexpr double kCountTolerance = 0.10;
  const double expected = 6.0 * kEdge * kEdge / (kSpacing * kSpacing);
  EXPECT_NEAR(samples->size(), expected, kCountTolerance * expected);
  EXPECT_TRUE(samples->has_normals());
}

TEST(MeshSamplingTest, EverySampleLiesOnTheSurfaceWithItsFaceNormal) {
  const TriangleMesh cube = Cube();

  const auto samples = SampleMeshSurface(cube, {.spacing = kSpacing, .seed = 3});

  ASSERT_THAT(samples, IsOk());
  for (int i = 0; i < samples->size(); ++i) {
    const Eigen::Vector3d p = samples->points.col(i);
    const int axis = FaceAxis(p);
    EXPECT_NEAR(std::abs(p[axis]), 0.5 * kEdge, kOnSurfaceTolerance) << "sample " << i;
    const Eigen::Vector3d outward = std::copysign(1.0, p[axis]) * Eigen::Vector3d::Unit(axis);
    EXPECT_LT((samples->normals.col(i) - outward).norm(), kNormalTolerance) << "sample " << i;
  }
}

TEST(MeshSamplingTest, EveryFaceIsCoveredAlike) {
  const TriangleMesh cube = Cube();

  const auto samples = SampleMeshSurface(cube, {.spacing = kSpacing, .seed = 4});

  ASSERT_THAT(samples, IsOk());
  std::vector<int> per_face(6, 0);
  for (int i = 0; i < samples->size(); ++i) {
    const Eigen::Vector3d p = samples->points.col(i);
    const int axis = FaceAxis(p);
    ++per_face[2 * axis + (p[axis] > 0 ? 1 : 0)];
  }
  constexpr double kFaceTolerance = 0.15;  // Edge voxels are shared by two faces.
  for (const int count : per_face)
    EXPECT_NEAR(count, samples->size() / 6.0, kFaceTolerance * count);
}

TEST(MeshSamplingTest, NeighbourSpacingIsNotFarBelowSpacing) {
  const auto samples = SampleMeshSurface(Cube(), {.spacing = kSpacing, .seed = 5});
  ASSERT_THAT(samples, IsOk());
  const NearestNeighborIndex index(samples->points);

  std::vector<double> gaps;
  for (int i = 0; i < samples->size(); ++i) {
    gaps.push_back(std::sqrt(index.KNearest(samples->points.col(i), 2)[1].distance_squared));
  }
  std::sort(gaps.begin(), gaps.end());

  // The sample kept per voxel is the candidate nearest the voxel centre, so neighbours sit about
  // one spacing apart; two samples can only come close when both drift to a shared voxel face.
  EXPECT_GT(gaps[gaps.size() / 2], 0.75 * kSpacing);   // Median.
  EXPECT_GT(gaps[gaps.size() / 100], 0.3 * kSpacing);  // 1st percentile.
  EXPECT_LT(gaps[gaps.size() / 2], 1.25 * kSpacing);
}

TEST(MeshSamplingTest, SameSeedGivesIdenticalSamples) {
  const TriangleMesh cube = Cube();

  const auto a = SampleMeshSurface(cube, {.spacing = kSpacing, .seed = 11});
  const auto b = SampleMeshSurface(cube, {.spacing = kSpacing, .seed = 11});

  ASSERT_THAT(a, IsOk());
  ASSERT_THAT(b, IsOk());
  EXPECT_EQ(a->points, b->points);
  EXPECT_EQ(a->normals, b->normals);
}

TEST(MeshSamplingTest, DifferentSeedsGiveDifferentSamples) {
  const TriangleMesh cube = Cube();

  const auto a = SampleMeshSurface(cube, {.spacing = kSpacing, .seed = 11});
  const auto b = SampleMeshSurface(cube, {.spacing = kSpacing, .seed = 12});

  ASSERT_THAT(a, IsOk());
  ASSERT_THAT(b, IsOk());
  EXPECT_FALSE(a->points.cols() == b->points.cols() && a->points == b->points);
}

TEST(MeshSamplingTest, RejectsBadOptionsAndEmptyMeshes) {
  const TriangleMesh cube = Cube();
  TriangleMesh degenerate = cube;
  degenerate.vertices.setZero();

  const auto zero_spacing = SampleMeshSurface(cube, {.spacing = 0.0});

  EXPECT_THAT(zero_spacing, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("spacing")));
  EXPECT_THAT(SampleMeshSurface(cube, {.spacing = NAN}),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(SampleMeshSurface(cube, {.oversampling = 0}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("oversampling")));
  EXPECT_THAT(SampleMeshSurface(TriangleMesh{}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("empty")));
  EXPECT_THAT(SampleMeshSurface(degenerate),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("zero area")));
}

TEST(MeshSamplingTest, MillimetreMeshAtMetreSpacingIsRejectedWithAHint) {
  const TriangleMesh cube_in_mm = MakeBoxMesh(Eigen::Vector3d::Constant(500.0));

  const auto samples = SampleMeshSurface(cube_in_mm, {.spacing = 0.001});

  EXPECT_THAT(samples, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("millimetres")));
}

}  // namespace
}  // namespace fitgrasp
