#include "core/planning/bin_collision.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/planning/grasp_collision_checker.h"
#include "tests/testing/collision_volume.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::DefaultGripper;
using testing::DefaultVolume;
using testing::Pose;

// A 0.30 x 0.20 m bin, 0.12 m walls, seen by a camera 0.7 m above its floor and turned about
// its optical axis: the bin frame B is not aligned with C.
BinModel Bin() {
  BinModel bin;
  bin.inner_size = {0.30, 0.20};
  bin.X_CB = Pose({0.02, -0.01, 0.70}, {0, 0, 0.3}) * Pose({0, 0, 0}, {M_PI, 0, 0});
  return bin;
}

// The default gripper pointing down into the bin (z_G = −z_B), its origin at `p_B`, turned by
// `turn_B` (a rotation vector in B) about that origin.
Eigen::Isometry3d GripperInBin(const Eigen::Vector3d& p_B, const Eigen::Vector3d& turn_B) {
  return Bin().X_CB * Pose(p_B, {0, 0, 0}) * Pose({0, 0, 0}, turn_B) *
         Pose({0, 0, 0}, {M_PI, 0, 0});
}

// Largest y_B of the palm box's corners with the gripper at X_CG.
double PalmMaxY_B(const Eigen::Isometry3d& X_CG) {
  const GripperBox& palm = DefaultGripper().spec().palm_boxes.at(0);
  double y = -1e9;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner_P((i & 1 ? 0.5 : -0.5) * palm.size.x(),
                                   (i & 2 ? 0.5 : -0.5) * palm.size.y(),
                                   (i & 4 ? 0.5 : -0.5) * palm.size.z());
    y = std::max(y, (Bin().X_CB.inverse() * X_CG * palm.X_GB * corner_P).y());
  }
  return y;
}

CollisionVerdict Check(const Eigen::Isometry3d& X_CG, const BinCollisionOptions& options = {},
                       double approach_distance = 0.0) {
  const auto checker = BinCollisionChecker::Create(Bin(), options);
  EXPECT_TRUE(checker.ok()) << checker.status();
  return checker->Check(DefaultVolume().solids(), X_CG, 0.020, 0.025, approach_distance);
}

TEST(BinCollisionTest, AGripperInTheMiddleOfTheBinIsFree) {
  // Groove centre 10 mm above the floor: the fingertips 5.5 mm above it.
  const CollisionVerdict v = Check(GripperInBin({0.0, 0.0, 0.010}, {0, 0, 0}), {}, 0.10);

  EXPECT_TRUE(v.collision_free) << v.phase << " " << v.part;
}

TEST(BinCollisionTest, APalmCornerAFractionOfAMillimetreIntoAWallIsAHit) {
  // Tilted and turned, so that only one corner of the palm reaches the +y wall.
  const Eigen::Vector3d turn(0.35, 0.0, 0.5);
  Eigen::Isometry3d X_CG = GripperInBin({0.0, 0.0, 0.020}, turn);
  const double hy = 0.5 * Bin().inner_size.y();
  const double into = 0.0006;
  X_CG = GripperInBin({0.0, hy + into - PalmMaxY_B(X_CG), 0.020}, turn);
  ASSERT_NEAR(PalmMaxY_B(X_CG), hy + into, 1e-9);
  // The same corner 0.6 mm short of the wall is free.
  const Eigen::Isometry3d short_of =
      Bin().X_CB * Pose({0, -2 * into, 0}, {0, 0, 0}) * Bin().X_CB.inverse() * X_CG;

  const CollisionVerdict hit = Check(X_CG);
  const CollisionVerdict free = Check(short_of);
  // The bin's faces sampled every 3 mm put fewer than 3 points in the corner's wedge.
  const SceneCollisionChecker samples(SampleBinSurfaces(Bin(), 0.003));
  const CollisionVerdict sampled =
      samples.Check(DefaultVolume(), X_CG, 0.020, {.approach_distance = 0.0, .min_points = 3});

  EXPECT_FALSE(hit.collision_free);
  EXPECT_EQ(hit.part, "palm:body");
  EXPECT_EQ(hit.phase, "grasp");
  EXPECT_TRUE(free.collision_free) << free.phase << " " << free.part;
  EXPECT_TRUE(sampled.collision_free) << "the samples caught it: the test shows nothing";
}

TEST(BinCollisionTest, ATiltedApproachThroughTheWallIsAHit) {
  // Leaning 45° toward the −x wall, the jaw's centre 110 mm from it: the wrist clears the wall by
  // 11 mm at the grasp, but comes in through it.
  const double hx = 0.5 * Bin().inner_size.x();
  const Eigen::Isometry3d X_CG = GripperInBin({-hx + 0.110, 0.0, 0.015}, {0, -M_PI / 4.0, 0});

  const CollisionVerdict at_grasp = Check(X_CG);
  const CollisionVerdict swept = Check(X_CG, {}, 0.10);

  EXPECT_TRUE(at_grasp.collision_free) << at_grasp.part;
  EXPECT_FALSE(swept.collision_free);
  EXPECT_EQ(swept.phase, "approach");
  EXPECT_EQ(swept.part, "wrist:adapter");
}

// Lowest z_B of the finger meshes' vertices with the gripper at X_CG and jaw `width`.
double FingersMinZ_B(const Eigen::Isometry3d& X_CG, double width) {
  const GripperCollisionModel& solids = DefaultVolume().solids();
  double z = 1e9;
  for (int part = 0; part < solids.num_parts(); ++part) {
    const GripperPart& p = solids.parts()[static_cast<size_t>(part)];
    if (p.kind != GripperPartKind::kFinger) continue;
    const Eigen::Isometry3d X_BP = Bin().X_CB.inverse() * X_CG * solids.X_GP(part, width);
    z = std::min(z, (X_BP * p.mesh_P.vertices).row(2).minCoeff());
  }
  return z;
}

TEST(BinCollisionTest, AFingerOpenedAtTheGraspIntoTheFloorIsAHit) {
  // The jaw axis tilted 30° off the floor: opening from 20 to 25 mm lowers one finger by
  // 1.25 mm, to 22.5 mm (the closing step between) by 0.625 mm. Its lowest vertex stands 0.8 mm
  // above the floor at the fitted width. The sweep's first pose, 2 mm back along the approach,
  // lifts it 1.7 mm; only the jaw fully open at the grasp itself reaches into the floor.
  const Eigen::Vector3d turn(M_PI / 6.0, 0.0, 0.0);
  Eigen::Isometry3d X_CG = GripperInBin({0.0, 0.0, 0.020}, turn);
  X_CG = GripperInBin({0.0, 0.0, 0.020 + 0.0008 - FingersMinZ_B(X_CG, 0.020)}, turn);
  ASSERT_NEAR(FingersMinZ_B(X_CG, 0.020), 0.0008, 1e-9);
  ASSERT_GT(FingersMinZ_B(X_CG, 0.0225), 0.0);
  ASSERT_LT(FingersMinZ_B(X_CG, 0.025), 0.0);

  // A 20 mm approach: the full 10 cm would carry the tilted palm into the +y wall.
  const CollisionVerdict v = Check(X_CG, {}, 0.02);

  EXPECT_FALSE(v.collision_free);
  EXPECT_EQ(v.phase, "closing") << v.part;
  EXPECT_EQ(v.part.rfind("finger:", 0), 0u) << v.part;
}

TEST(BinCollisionTest, FingertipsBelowTheFloorAreAHit) {
  // Groove centre 3 mm above the floor: the fingertips 1.5 mm below it.
  const CollisionVerdict v = Check(GripperInBin({0.0, 0.0, 0.003}, {0, 0, 0}));

  EXPECT_FALSE(v.collision_free);
  EXPECT_EQ(v.part.rfind("finger:", 0), 0u) << v.part;
  EXPECT_EQ(v.phase, "grasp");
}

TEST(BinCollisionTest, WallClearanceKeepsTheGripperThatFarFromTheWalls) {
  // The palm's +y face (35 mm from the jaw's centre) 1.5 mm short of the +y wall.
  const double hy = 0.5 * Bin().inner_size.y();
  const Eigen::Isometry3d X_CG = GripperInBin({0.0, hy - 0.035 - 0.0015, 0.020}, {0, 0, 0});

  EXPECT_TRUE(Check(X_CG, {.wall_clearance = 0.001}).collision_free);
  const CollisionVerdict v = Check(X_CG, {.wall_clearance = 0.002});
  EXPECT_FALSE(v.collision_free);
  EXPECT_EQ(v.part, "palm:body");
}

TEST(BinCollisionTest, BadOptionsAndBinsAreErrorsNamingTheValue) {
  const auto negative = BinCollisionChecker::Create(Bin(), {.wall_clearance = -0.001});
  const auto no_step = BinCollisionChecker::Create(Bin(), {.sweep_step = 0.0});
  BinModel flat = Bin();
  flat.wall_height = 0.0;
  const auto bad_bin = BinCollisionChecker::Create(flat);

  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.status().message().find("wall_clearance"), std::string::npos);
  EXPECT_NE(negative.status().message().find("-0.001"), std::string::npos);
  ASSERT_FALSE(no_step.ok());
  EXPECT_NE(no_step.status().message().find("sweep_step"), std::string::npos);
  ASSERT_FALSE(bad_bin.ok());
  EXPECT_NE(bad_bin.status().message().find("wall_height"), std::string::npos);
}

}  // namespace
}  // namespace fitgrasp
