// System test on real CAD material from ../shared/data (not part of the repository): skips when
// that folder is absent, and never copies anything from it.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_sampling.h"
#include "core/geometry/point_cloud.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::IsOk;

constexpr double kExtentTolerance = 1e-4;  // m: the data README lists extents to 0.1 mm.
constexpr double kSpacing = 0.0005;        // m: 0.5 mm, well below the parts' 8-10 mm.
constexpr double kUnitTolerance = 1e-9;

struct RealMesh {
  std::string name;  // Test name suffix.
  std::string file;
  Eigen::Vector3d extent_mm;  // As listed in ../shared/data/README.md.
};

class RealMeshTest : public ::testing::TestWithParam<RealMesh> {
 protected:
  std::string PathOrSkip() const {
    const std::string path = testing::SourcePath("../shared/data/meshes/" + GetParam().file);
    if (!std::filesystem::exists(path)) return "";
    return path;
  }
};

INSTANTIATE_TEST_SUITE_P(
    SharedData, RealMeshTest,
    ::testing::Values(
        RealMesh{"SpiderShaft", "bullet_diff_spider_shaft.stl", {8.6428, 9.8, 36.6538}},
        RealMesh{"Gearwheel", "npm_stl-models_gearwheel.bin.stl", {41.7202, 41.7202, 8.0}}),
    [](const ::testing::TestParamInfo<RealMesh>& param) { return param.param.name; });

TEST_P(RealMeshTest, MillimetreMeshLoadsInMetres) {
  const std::string path = PathOrSkip();
  if (path.empty()) GTEST_SKIP() << "../shared/data is absent";

  const auto mesh = LoadMesh(path, 0.001);

  ASSERT_THAT(mesh, IsOk());
  const Eigen::Vector3d extent = BoundingBox(mesh->vertices).Extent();
  EXPECT_LT((extent - 0.001 * GetParam().extent_mm).cwiseAbs().maxCoeff(), kExtentTolerance)
      << extent.transpose();
  EXPECT_GT(SignedVolume(*mesh), 0.0);  // Closed and outward: sampled normals point out.
}

TEST_P(RealMeshTest, SamplesLieInsideTheMeshBoundsWithUnitNormals) {
  const std::string path = PathOrSkip();
  if (path.empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto mesh = LoadMesh(path, 0.001);
  ASSERT_THAT(mesh, IsOk());

  const auto samples = SampleMeshSurface(*mesh, {.spacing = kSpacing});

  ASSERT_THAT(samples, IsOk());
  const AlignedBox bounds = BoundingBox(mesh->vertices);
  const AlignedBox sampled = BoundingBox(samples->points);
  EXPECT_TRUE((sampled.min.array() >= bounds.min.array() - 1e-12).all());
  EXPECT_TRUE((sampled.max.array() <= bounds.max.array() + 1e-12).all());
  EXPECT_LT((sampled.Extent() - bounds.Extent()).cwiseAbs().maxCoeff(), 2.0 * kSpacing);
  EXPECT_LT((samples->normals.colwise().norm().array() - 1.0).abs().maxCoeff(), kUnitTolerance);
  // One sample per occupied voxel: about area / spacing^2 on parts much larger than a voxel;
  // curved and thin features touch fewer whole voxels, hence the wider band than on the cube.
  const double expected = SurfaceArea(*mesh) / (kSpacing * kSpacing);
  EXPECT_NEAR(samples->size(), expected, 0.25 * expected);
}

}  // namespace
}  // namespace fitgrasp
