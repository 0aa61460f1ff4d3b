#include "core/sim/bin_model.h"

#include <gtest/gtest.h>

#include "tests/core/sim/mesh_oracles.h"

namespace fitgrasp {
namespace {

constexpr double kTol = 1e-9;

TEST(BinModelTest, MeshIsClosedOutwardWithTheWallVolume) {
  BinDescription bin;
  bin.inner_size = {0.3, 0.2};
  bin.wall_height = 0.1;
  bin.floor_thickness = 0.02;

  const TriangleMesh mesh = MakeBinMesh(bin);

  const double outer = 0.32 * 0.22 * 0.12, cavity = 0.3 * 0.2 * 0.1;
  EXPECT_TRUE(testing::IsClosedManifold(mesh));
  EXPECT_NEAR(SignedVolume(mesh), outer - cavity, kTol);
}

TEST(BinModelTest, InnerFloorIsAtZeroAndRimAtWallHeight) {
  const BinDescription bin;
  const TriangleMesh mesh = MakeBinMesh(bin);

  const std::vector<double> centre =
      testing::LineCrossings(mesh, {0.013, 0.007, 1.0}, {0.0, 0.0, -1.0});
  const double wall_x = 0.5 * bin.inner_size.x() + 0.5 * bin.wall_thickness;
  const std::vector<double> wall =
      testing::LineCrossings(mesh, {wall_x, 0.011, 1.0}, {0.0, 0.0, -1.0});

  ASSERT_EQ(centre.size(), 2u);
  EXPECT_NEAR(1.0 - centre[0], 0.0, kTol);
  EXPECT_NEAR(1.0 - centre[1], -bin.floor_thickness, kTol);
  ASSERT_EQ(wall.size(), 2u);
  EXPECT_NEAR(1.0 - wall[0], bin.wall_height, kTol);
}

TEST(BinModelTest, RejectsNonPositiveDimensionsNamingThem) {
  BinDescription bin;
  bin.inner_size.y() = 0.0;
  BinDescription thin;
  thin.wall_thickness = -0.01;

  const absl::Status size = ValidateBin(bin);
  const absl::Status wall = ValidateBin(thin);

  EXPECT_EQ(size.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(size.message().find("inner size y"), std::string::npos);
  EXPECT_NE(wall.message().find("wall thickness"), std::string::npos);
  EXPECT_TRUE(ValidateBin(BinDescription{}).ok());
}

}  // namespace
}  // namespace fitgrasp
