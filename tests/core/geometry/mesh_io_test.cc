#include "core/geometry/mesh_io.h"

#include <cmath>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
#include "tests/core/geometry/scoped_temp_dir.h"
#include "tests/testing/status_matchers.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::ScopedTempDir;
using ::fitgrasp::testing::StatusIs;
using ::testing::HasSubstr;

// STL stores float32 coordinates: a relative error of about 6e-8 per coordinate.
constexpr double kFloatRelativeTolerance = 1e-6;

TriangleMesh TestBox() { return MakeBoxMesh(Eigen::Vector3d(0.03, 0.02, 0.01)); }

// Largest distance from a vertex of `a` to the nearest vertex of `b`.
double VertexSetDistance(const TriangleMesh& a, const TriangleMesh& b) {
  double worst = 0.0;
  for (int i = 0; i < a.num_vertices(); ++i) {
    worst = std::max(worst, (b.vertices.colwise() - a.vertices.col(i)).colwise().norm().minCoeff());
  }
  return worst;
}

TEST(MeshIoTest, StlRoundTripKeepsTheWeldedMesh) {
  const ScopedTempDir dir;
  const TriangleMesh box = TestBox();

  ASSERT_THAT(SaveMeshStl(dir.File("box.stl"), box), IsOk());
  const auto loaded = LoadMesh(dir.File("box.stl"));

  ASSERT_THAT(loaded, IsOk());
  // STL repeats every vertex per facet; the loader welds them back to the 8 corners.
  EXPECT_EQ(loaded->num_vertices(), 8);
  EXPECT_EQ(loaded->num_triangles(), 12);
  EXPECT_LT(VertexSetDistance(*loaded, box), 0.03 * kFloatRelativeTolerance);
  EXPECT_NEAR(SignedVolume(*loaded), SignedVolume(box), 1e-5 * SignedVolume(box));
  EXPECT_NEAR(SurfaceArea(*loaded), SurfaceArea(box), 1e-5 * SurfaceArea(box));
}

TEST(MeshIoTest, StlRoundTripKeepsASmallMeshFarFromTheOrigin) {
  const ScopedTempDir dir;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(1.0, -2.0, 3.0);
  const TriangleMesh box = TransformMesh(TestBox(), X_WB);

  ASSERT_THAT(SaveMeshStl(dir.File("far.stl"), box), IsOk());
  const auto loaded = LoadMesh(dir.File("far.stl"));

  ASSERT_THAT(loaded, IsOk());
  EXPECT_EQ(loaded->num_vertices(), 8);
  EXPECT_EQ(loaded->num_triangles(), 12);
  EXPECT_LT(VertexSetDistance(*loaded, box), 3.0 * kFloatRelativeTolerance);
  EXPECT_NEAR(SignedVolume(*loaded), SignedVolume(box), 1e-3 * SignedVolume(box));
}

TEST(MeshIoTest, UnitScaleScalesEveryVertex) {
  const ScopedTempDir dir;
  const TriangleMesh box_mm = MakeBoxMesh(Eigen::Vector3d(30.0, 20.0, 10.0));
  ASSERT_THAT(SaveMeshStl(dir.File("box_mm.stl"), box_mm), IsOk());

  const auto loaded = LoadMesh(dir.File("box_mm.stl"), 0.001);

  ASSERT_THAT(loaded, IsOk());
  EXPECT_LT(VertexSetDistance(*loaded, TestBox()), 0.03 * kFloatRelativeTolerance);
  EXPECT_NEAR(SignedVolume(*loaded), SignedVolume(TestBox()), 1e-5 * SignedVolume(TestBox()));
}

TEST(MeshIoTest, MissingFileIsNotFound) {
  const ScopedTempDir dir;

  const auto loaded = LoadMesh(dir.File("absent.stl"));

  EXPECT_THAT(loaded, StatusIs(absl::StatusCode::kNotFound, HasSubstr(dir.File("absent.stl"))));
}

TEST(MeshIoTest, UnknownExtensionIsInvalidArgument) {
  const ScopedTempDir dir;
  ASSERT_THAT(SaveMeshStl(dir.File("box.stl"), TestBox()), IsOk());
  std::filesystem::copy_file(dir.File("box.stl"), dir.File("box.step"));

  const auto loaded = LoadMesh(dir.File("box.step"));

  EXPECT_THAT(loaded, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(".step")));
}

TEST(MeshIoTest, GarbageContentIsInvalidArgumentNamingTheFile) {
  const ScopedTempDir dir;
  std::ofstream(dir.File("junk.stl")) << "solid junk\nthis is not an stl file\nendsolid\n";
  std::ofstream(dir.File("junk.obj")) << "not an obj file at all\n";

  const auto stl = LoadMesh(dir.File("junk.stl"));
  const auto obj = LoadMesh(dir.File("junk.obj"));

  EXPECT_THAT(stl, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(dir.File("junk.stl"))));
  EXPECT_THAT(obj, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(dir.File("junk.obj"))));
}

TEST(MeshIoTest, NonPositiveUnitScaleIsInvalidArgument) {
  const ScopedTempDir dir;
  ASSERT_THAT(SaveMeshStl(dir.File("box.stl"), TestBox()), IsOk());

  const auto zero = LoadMesh(dir.File("box.stl"), 0.0);

  EXPECT_THAT(zero, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("unit scale")));
  EXPECT_THAT(LoadMesh(dir.File("box.stl"), -0.001), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(LoadMesh(dir.File("box.stl"), INFINITY),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(MeshIoTest, SaveIntoAMissingFolderIsInternal) {
  const ScopedTempDir dir;

  const absl::Status status = SaveMeshStl(dir.File("no/such/folder/box.stl"), TestBox());

  EXPECT_THAT(status, StatusIs(absl::StatusCode::kInternal, HasSubstr("box.stl")));
}

}  // namespace
}  // namespace fitgrasp
