#include "core/planning/planning_scene.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/common/thread_pool.h"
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
  ScenePreparationOptions with_floor;
  with_floor.isf_floor_band = 0.0;
  ScenePreparationOptions whole = with_floor;
  whole.fit_bin_contents_only = false;

  const auto contents = PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft(), with_floor);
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

// Height of every level-0 surface point above the bin floor (z_B).
Eigen::ArrayXd SurfaceHeights(const PlanningScene& scene) {
  return (BinAroundTheShaft().X_CB.inverse() * scene.pyramid().level(0).points).row(2).array();
}

TEST(PlanningSceneTest, TheFloorBandIsLeftOutOfTheSurfaceAndWidensWithFloorNoise) {
  PointCloud cloud = testing::ShaftOnTable();
  const auto with_floor =
      PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft(), {.isf_floor_band = 0.0});
  const auto clean = PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft());
  ASSERT_TRUE(with_floor.ok() && clean.ok());
  EXPECT_LT(SurfaceHeights(*with_floor).minCoeff(), 1e-4);
  EXPECT_GE(SurfaceHeights(*clean).minCoeff(), 0.002);  // The default band.
  EXPECT_LT(clean->pyramid().level(0).points.cols(), with_floor->pyramid().level(0).points.cols());
  // Everything stays an obstacle.
  EXPECT_EQ(clean->obstacles().size(), with_floor->obstacles().size());

  // Floor noise of σ = 1.5 mm along the camera axis: the band grows to 2σ = 3 mm (ShaftOnTable's
  // table is the plane z = 0.5 in C).
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.0015);
  for (int i = 0; i < cloud.size(); ++i) {
    if (std::abs(cloud.points(2, i) - 0.5) < 1e-6) cloud.points(2, i) += noise(rng);
  }
  const auto noisy = PlanningScene::Build(cloud, std::nullopt, BinAroundTheShaft());
  ASSERT_TRUE(noisy.ok());
  EXPECT_GE(SurfaceHeights(*noisy).minCoeff(), 0.0028);
  EXPECT_LT(SurfaceHeights(*noisy).minCoeff(), 0.006);
}

// A 2 mm washer in 0.9 mm of floor noise: without flat parts a sprinkle of its points (those
// the noise lifts past the 3 mm floor margin) is the region, and the fitted surface keeps what
// clears the floor band. With them the washer is one part, flattened onto its height, in the
// region and the surface down to the floor; the floor's points leave the surface and the
// obstacles.
TEST(PlanningSceneTest, FlatPartsJoinTheRegionAndTheFloorLeavesTheObstacles) {
  const PointCloud cloud = testing::WasherOnTable(0.002, 0.00525, 0.013, 2);
  ScenePreparationOptions on;
  on.flat_parts.min_height = 0.0012;
  on.side_completion.enabled = true;  // As grippers/washer/gripper.yaml sets it.
  on.side_completion.min_step = 0.0015;
  on.side_completion.spacing = 0.0005;
  on.side_completion.look_ahead_cells = 2;
  const auto off = PlanningScene::Build(cloud, std::nullopt, testing::BinOnTable());
  const auto flat = PlanningScene::Build(cloud, std::nullopt, testing::BinOnTable(), on);

  ASSERT_TRUE(off.ok()) << off.status();
  ASSERT_TRUE(flat.ok()) << flat.status();
  EXPECT_EQ(off->flat_parts(), 0);
  EXPECT_EQ(flat->flat_parts(), 1);
  EXPECT_LT(off->region().size(), 100);
  EXPECT_GT(flat->region().size(), 250);
  for (int i = 0; i < flat->region().size(); ++i) {
    EXPECT_LT(flat->region().points.col(i).head<2>().norm(), 0.014);
  }
  for (int i = 0; i < flat->region().size(); ++i) {
    EXPECT_NEAR(flat->region().points(2, i), 0.498, 0.0003);  // Flattened onto its 2 mm.
  }
  // The surface: the washer's face and its virtual walls, nothing of the floor.
  const Eigen::Matrix3Xd& surface = flat->pyramid().level(0).points;
  EXPECT_EQ(surface.cols(), flat->region().size() + flat->virtual_points());
  EXPECT_GT(flat->virtual_points(), 100);
  auto on_walls = [](const Eigen::Matrix3Xd& p) {
    int n = 0;
    for (int i = 0; i < p.cols(); ++i) n += p.col(i).head<2>().norm() < 0.0145;
    return n;
  };
  EXPECT_EQ(on_walls(surface), surface.cols());
  // Without the floor's points the obstacles are the washer, the virtual walls and the bin.
  EXPECT_LT(flat->obstacles().size(), off->obstacles().size() - off->cloud().size() * 9 / 10);
}

TEST(PlanningSceneTest, WithoutABinOnlyASupportingPlaneIsLeftOutOfTheSurface) {
  // On a table the table goes. A slab's front face is the dominant plane too, but its back
  // face lies behind it: not a support, so both faces stay a surface.
  const auto table = PlanningScene::Build(testing::ShaftOnTable(), std::nullopt, std::nullopt);
  PointCloud slab = testing::SlabFaces(0.006, 0.06, 0.001);
  slab.points.colwise() += Eigen::Vector3d(0.0, 0.0, 0.5);
  slab.sensor_origin = Eigen::Vector3d::Zero();
  const auto plate = PlanningScene::Build(slab, std::nullopt, std::nullopt);

  ASSERT_TRUE(table.ok() && plate.ok());
  ASSERT_TRUE(table->support_plane().has_value());
  EXPECT_LT(table->pyramid().level(0).points.cols(), table->cloud().size() / 2);
  EXPECT_EQ(plate->pyramid().level(0).points.cols(), plate->cloud().size());
}

// Side completion's walls join the ISF surface, and the scene says which surface points they
// are: on the flat bar (top face seen, sides not) every flagged point lies on the bar's hidden
// sides with a level normal; measured points are not flagged.
TEST(PlanningSceneTest, TheSurfaceKnowsWhichOfItsPointsAreVirtual) {
  const PointCloud cloud = testing::FlatBarOnTable();  // Bar |x| <= 30 mm, |y| <= 10 mm.
  ScenePreparationOptions completed;
  completed.side_completion.enabled = true;

  const auto with = PlanningScene::Build(cloud, std::nullopt, std::nullopt, completed);
  const auto without = PlanningScene::Build(cloud, std::nullopt, std::nullopt);

  ASSERT_TRUE(with.ok()) << with.status();
  ASSERT_TRUE(without.ok()) << without.status();
  ASSERT_GT(with->virtual_points(), 100);
  const SceneLevel& surface = with->pyramid().level(0);
  int flagged = 0;
  for (int i = 0; i < surface.points.cols(); ++i) {
    if (!with->IsVirtualSurfacePoint(i)) continue;
    ++flagged;
    EXPECT_LT(std::abs(surface.normals(2, i)), 0.01) << i;  // Level on the fitted table,
    // Between the top face (z = 0.494 with 0.8 mm noise) and the table, on a side.
    EXPECT_GT(surface.points(2, i), 0.494 - 0.003) << i;
    EXPECT_LT(surface.points(2, i), 0.5) << i;
    const Eigen::Vector3d p = surface.points.col(i);
    EXPECT_LT(std::min(std::abs(std::abs(p.x()) - 0.030), std::abs(std::abs(p.y()) - 0.010)), 0.002)
        << i;
  }
  // The walls' lowest points lie in the table's band, left out of the surface (273 of the 457
  // virtual points are surface).
  EXPECT_GT(flagged, with->virtual_points() / 2);
  EXPECT_LE(flagged, with->virtual_points());
  // The measured top face is not flagged: its points are the first of the surface.
  EXPECT_FALSE(with->IsVirtualSurfacePoint(0));
  EXPECT_FALSE(with->IsVirtualSurfacePoint(-1));
  EXPECT_FALSE(with->IsVirtualSurfacePoint(static_cast<int>(surface.points.cols())));
  EXPECT_EQ(without->virtual_points(), 0);
  for (int i = 0; i < without->pyramid().level(0).points.cols(); ++i) {
    ASSERT_FALSE(without->IsVirtualSurfacePoint(i)) << i;
  }
}

TEST(PlanningSceneTest, NormalsEstimatedOnThePoolsThreadsAreTheSameAsOnOne) {
  PointCloud cloud = testing::ShaftOnTable();
  cloud.normals.resize(3, 0);  // A cloud without normals, as from most sensors.
  ThreadPool pool(2);

  const auto alone = PlanningScene::Build(cloud, std::nullopt, std::nullopt);
  const auto pooled = PlanningScene::Build(cloud, std::nullopt, std::nullopt, {}, &pool);

  ASSERT_TRUE(alone.ok() && pooled.ok());
  ASSERT_TRUE(alone->estimated_normals() && pooled->estimated_normals());
  ASSERT_EQ(alone->cloud().size(), pooled->cloud().size());
  EXPECT_TRUE(alone->cloud().normals.isApprox(pooled->cloud().normals, 1e-12));
}

}  // namespace
}  // namespace fitgrasp
