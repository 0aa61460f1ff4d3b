#include "core/planning/planning_scene.h"

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

// A bin around the shaft of ShaftOnTable: floor at the table (z = 0.5), +z_B toward the camera.
BinModel BinAroundTheShaft() {
  BinModel bin;
  bin.inner_size = {0.2, 0.1};
  bin.X_CB = testing::Pose({0.0, 0.0, 0.5}, {M_PI, 0, 0});
  return bin;
}

TEST(PlanningSceneTest, WithABinISFFitsOnlyTheContentsAndTheFloor) {
  const PointCloud cloud = testing::ShaftOnTable();
  ScenePreparationOptions whole;
  whole.fit_bin_contents_only = false;

  const auto contents = PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft());
  const auto everything = PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft(), whole);

  ASSERT_TRUE(contents.ok() && everything.ok());
  const Eigen::Matrix3Xd& surface = contents->pyramid().level(0).points;
  EXPECT_EQ(everything->pyramid().level(0).points.cols(), everything->cloud().size());
  // The shaft and the floor under it: more than the seeding region, less than the whole table.
  EXPECT_GT(surface.cols(), contents->region().size());
  EXPECT_LT(surface.cols(), contents->cloud().size() / 2);
  const Eigen::Matrix3Xd surface_B = BinAroundTheShaft().X_CB.inverse() * surface;
  EXPECT_LE(surface_B.row(0).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LE(surface_B.row(1).cwiseAbs().maxCoeff(), 0.05);
  // The table stays an obstacle either way.
  EXPECT_EQ(contents->obstacles().size(), everything->obstacles().size());
}

}  // namespace
}  // namespace fitgrasp
