#include "core/planning/grasp_collision_checker.h"

#include <gtest/gtest.h>

#include "core/gripper/gripper_yaml.h"
#include "tests/testing/collision_volume.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::DefaultVolume;
using testing::Pose;

// The gripper at a known pose in C; obstacle points are given in G and mapped to C.
const Eigen::Isometry3d kX_CG = Pose({0.1, -0.05, 0.5}, {0.2, -0.1, 0.3});

CollisionVerdict CheckPointsInG(const std::vector<Eigen::Vector3d>& points_G, double width) {
  Eigen::Matrix3Xd points_C(3, static_cast<Eigen::Index>(points_G.size()));
  for (size_t i = 0; i < points_G.size(); ++i)
    points_C.col(static_cast<Eigen::Index>(i)) = kX_CG * points_G[i];
  // One point is enough here: these tests are about the geometry of each phase.
  return SceneCollisionChecker(points_C).Check(DefaultVolume(), kX_CG, width, {.min_points = 1});
}

TEST(GraspCollisionCheckerTest, PointsBetweenTheFingersAreFree) {
  // The grasped part: points on a 20 mm circle about the groove axis (x), and its centre line.
  std::vector<Eigen::Vector3d> part;
  for (int i = 0; i < 36; ++i) {
    const double a = i * M_PI / 18.0;
    part.emplace_back(0.005, 0.010 * std::cos(a), 0.010 * std::sin(a));
  }
  part.emplace_back(0.0, 0.0, 0.0);

  EXPECT_TRUE(CheckPointsInG(part, 0.020).collision_free);
}

TEST(GraspCollisionCheckerTest, PointInsideThePalmCollidesAtTheGrasp) {
  const CollisionVerdict v = CheckPointsInG({{0.0, 0.0, -0.060}}, 0.020);

  EXPECT_FALSE(v.collision_free);
  EXPECT_EQ(v.part, "palm:body");
  EXPECT_EQ(v.phase, "grasp");
}

TEST(GraspCollisionCheckerTest, PointInsideAFingerCollidesUnlessAtTheContactFace) {
  // Groove bottom of the +y finger at y = 10 mm; its body extends to y = 16 mm.
  const CollisionVerdict deep = CheckPointsInG({{0.0, 0.013, 0.0}}, 0.020);
  const CollisionVerdict touching = CheckPointsInG({{0.0, 0.0105, 0.0}}, 0.020);

  EXPECT_FALSE(deep.collision_free);
  EXPECT_EQ(deep.part, "finger:right");
  EXPECT_TRUE(touching.collision_free);  // 0.5 mm into the groove: within the 1 mm allowance.
}

TEST(GraspCollisionCheckerTest, PointAboveTheGripperCollidesOnTheApproach) {
  // 50 mm behind the palm along −z_G: hit only by the gripper coming in.
  const CollisionVerdict v = CheckPointsInG({{0.0, 0.0, -0.16}}, 0.020);

  EXPECT_FALSE(v.collision_free);
  EXPECT_EQ(v.phase, "approach");
}

TEST(GraspCollisionCheckerTest, NeighbourBesideTheFittedFingerBlocksTheOpenJaw) {
  // Behind the +y finger's back face (y = 16 mm at width 20 mm), above the groove: free for
  // the fitted finger but inside it when the jaw is open for the approach (30 mm: 21 mm).
  const Eigen::Vector3d p(0.0, 0.0175, -0.008);
  const CollisionVerdict fitted = CheckPointsInG({p}, 0.020);
  const CollisionVerdict at_open_width = CheckPointsInG({p}, 0.030);

  EXPECT_FALSE(fitted.collision_free);
  EXPECT_EQ(fitted.phase, "approach");
  EXPECT_FALSE(at_open_width.collision_free);
  EXPECT_EQ(at_open_width.phase, "grasp");
}

TEST(GraspCollisionCheckerTest, ApproachMarginFindsANeighbourJustBehindTheOpenFinger) {
  // 2 mm behind the +y finger's back at the 30 mm approach opening (y = 21 mm), above the
  // groove: missed by the opened finger, inside it shifted 3 mm across the approach.
  Eigen::Matrix3Xd points_C(3, 1);
  points_C.col(0) = kX_CG * Eigen::Vector3d(0.0, 0.023, -0.008);
  const SceneCollisionChecker checker(points_C);
  auto approach = [&](double margin) {
    return checker.CheckApproach(DefaultVolume(), kX_CG, 0.020,
                                 {.min_points = 1, .approach_margin = margin});
  };

  EXPECT_TRUE(checker.Check(DefaultVolume(), kX_CG, 0.020, {.min_points = 1}).collision_free);
  EXPECT_TRUE(approach(0.0).collision_free);
  EXPECT_TRUE(approach(0.001).collision_free);
  const CollisionVerdict tight = approach(0.003);
  EXPECT_FALSE(tight.collision_free);
  EXPECT_EQ(tight.part, "finger:right");
  EXPECT_EQ(tight.phase, "approach");
}

TEST(GraspCollisionCheckerTest, ASingleOutlierInThePalmDoesNotVetoButThreePointsDo) {
  const std::vector<Eigen::Vector3d> one = {{0.0, 0.0, -0.060}};
  const std::vector<Eigen::Vector3d> three = {
      {0.0, 0.0, -0.060}, {0.005, 0.0, -0.060}, {0.0, 0.005, -0.060}};
  auto check = [](const std::vector<Eigen::Vector3d>& points_G) {
    Eigen::Matrix3Xd points_C(3, static_cast<Eigen::Index>(points_G.size()));
    for (size_t i = 0; i < points_G.size(); ++i)
      points_C.col(static_cast<Eigen::Index>(i)) = kX_CG * points_G[i];
    return SceneCollisionChecker(points_C).Check(DefaultVolume(), kX_CG, 0.020, {.min_points = 3});
  };

  EXPECT_TRUE(check(one).collision_free);
  EXPECT_FALSE(check(three).collision_free);
}

TEST(GraspCollisionCheckerTest, WiderJawMovesTheFingersOut) {
  const Eigen::Vector3d p(0.0, 0.017, 0.0);  // Beside the +y finger's back at width 20 mm.

  EXPECT_TRUE(CheckPointsInG({p}, 0.010).collision_free);
  EXPECT_FALSE(CheckPointsInG({p}, 0.030).collision_free);
}

// grippers/bore: two blades whose convex outer arcs (apex at |y| = width / 2, z in [-4, 4] mm)
// open against a bore wall.
const GripperCollisionVolume& BoreDefaultVolume() {
  static const GripperModel* bore =
      new GripperModel(*LoadGripper(testing::SourcePath("grippers/bore")));
  static const GripperCollisionVolume* volume =
      new GripperCollisionVolume(*GripperCollisionVolume::Create(*bore));
  return *volume;
}

CollisionVerdict CheckBorePointsInG(const std::vector<Eigen::Vector3d>& points_G, double width,
                                    double contact_allowance) {
  Eigen::Matrix3Xd points_C(3, static_cast<Eigen::Index>(points_G.size()));
  for (size_t i = 0; i < points_G.size(); ++i)
    points_C.col(static_cast<Eigen::Index>(i)) = kX_CG * points_G[i];
  return SceneCollisionChecker(points_C).Check(
      BoreDefaultVolume(), kX_CG, width, {.min_points = 1, .contact_allowance = contact_allowance});
}

TEST(GraspCollisionCheckerTest, BoreBladesApproachClosedAndOpenOntoTheWall) {
  // A 16 mm bore's wall about z_G, 4 mm above to 3 mm below the grasp point.
  std::vector<Eigen::Vector3d> wall;
  for (int i = 0; i < 72; ++i) {
    const double a = i * M_PI / 36.0;
    for (double z = -0.004; z <= 0.003; z += 0.001)
      wall.emplace_back(0.008 * std::cos(a), 0.008 * std::sin(a), z);
  }
  // In the middle of the bore, where the closed blades (8 mm) come down: 3 mm off the axis the
  // -y blade is in the way of the approach.
  std::vector<Eigen::Vector3d> off_axis = wall;
  off_axis.emplace_back(0.0, -0.003, 0.0);

  EXPECT_TRUE(CheckBorePointsInG(wall, 0.016, 0.001).collision_free);
  const CollisionVerdict blocked = CheckBorePointsInG(off_axis, 0.016, 0.001);
  EXPECT_FALSE(blocked.collision_free);
  EXPECT_EQ(blocked.phase, "approach");
  EXPECT_EQ(blocked.part, "finger:left");
}

TEST(GraspCollisionCheckerTest, AWallPointTheFittedBladeTouchesDoesNotBlockItsOpening) {
  // 1.5 mm inside the +y blade's apex at width 16 mm: inside the blade on its way out (13.3 mm)
  // as well. Within a 2 mm allowance (a noisy fit's) it is the surface the blade opens onto.
  const std::vector<Eigen::Vector3d> noisy_wall = {{0.0, 0.0065, 0.0}};

  EXPECT_TRUE(CheckBorePointsInG(noisy_wall, 0.016, 0.002).collision_free);
  const CollisionVerdict tight = CheckBorePointsInG(noisy_wall, 0.016, 0.001);
  EXPECT_FALSE(tight.collision_free);
  EXPECT_EQ(tight.phase, "grasp");
  EXPECT_EQ(tight.part, "finger:right");
}

}  // namespace
}  // namespace fitgrasp
