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

TEST(PlanningSceneTest, WithABinISFFitsOnlyWhatIsInsideIt) {
  const PointCloud cloud = testing::ShaftOnTable();
  ScenePreparationOptions whole;
  whole.fit_bin_contents_only = false;

  const auto contents = PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft());
  const auto everything = PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft(), whole);

  ASSERT_TRUE(contents.ok() && everything.ok());
  EXPECT_EQ(contents->pyramid().level(0).points.cols(), contents->region().size());
  EXPECT_EQ(everything->pyramid().level(0).points.cols(), everything->cloud().size());
  EXPECT_LT(contents->region().size(), contents->cloud().size() / 2);  // The table is left out.
  // The table stays an obstacle either way.
  EXPECT_EQ(contents->obstacles().size(), everything->obstacles().size());
}

}  // namespace
}  // namespace fitgrasp
