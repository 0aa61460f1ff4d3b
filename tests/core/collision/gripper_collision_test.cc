#include "core/collision/gripper_collision.h"

#include <random>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/collision/fcl_mesh.h"
#include "core/geometry/mesh_primitives.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::DefaultGripper;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using testing::Pose;

constexpr double kReferenceWidth = 0.020;  // The default gripper's meshes are drawn here.

const GripperCollisionModel& Model() {
  static const GripperCollisionModel* model =
      new GripperCollisionModel(*GripperCollisionModel::Create(DefaultGripper()));
  return *model;
}

// Index of the part named `name`.
int PartIndex(const std::string& name) {
  const auto& parts = Model().parts();
  for (size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// A cube obstacle of edge `edge` centred at p_W.
std::unique_ptr<fcl::CollisionObjectd> Cube(double edge, const Eigen::Vector3d& p_W) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = p_W;
  return MakeFclObject(*MakeFclMesh(MakeBoxMesh(Eigen::Vector3d::Constant(edge))), X_WO);
}

TEST(GripperCollisionTest, ListsEveryPartOfTheDefaultGripper) {
  const auto& parts = Model().parts();

  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[0].name, "finger:left");
  EXPECT_EQ(parts[1].name, "finger:right");
  EXPECT_EQ(parts[2].name, "palm:body");
  EXPECT_EQ(parts[3].name, "wrist:adapter");
}

TEST(GripperCollisionTest, BoxInsideThePalmCollidesWithThePalmOnly) {
  const auto box = Cube(0.01, {0.0, 0.0, -0.06});  // The palm box is centred at z = -60 mm.

  const std::vector<int> hits = Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.02, *box);

  EXPECT_THAT(hits, ElementsAre(PartIndex("palm:body")));
  EXPECT_TRUE(Model().CollidesWith(Eigen::Isometry3d::Identity(), 0.02, *box));
}

TEST(GripperCollisionTest, FarAwayBoxIsFree) {
  const auto box = Cube(0.05, {0.5, 0.5, 0.5});

  const bool collides = Model().CollidesWith(Eigen::Isometry3d::Identity(), 0.02, *box);

  EXPECT_FALSE(collides);
  EXPECT_THAT(Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.02, *box), IsEmpty());
}

TEST(GripperCollisionTest, OpeningTheJawsMovesTheFingersOntoAnObstacle) {
  // 4 mm cube just outside the +y finger's back face (y = 16 mm at the reference width).
  const auto box = Cube(0.004, {0.0, 0.0195, -0.02});

  const std::vector<int> closed = Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.02, *box);
  const std::vector<int> open = Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.03, *box);

  EXPECT_THAT(closed, IsEmpty());
  EXPECT_THAT(open, ElementsAre(PartIndex("finger:right")));
  EXPECT_NEAR(Model().X_GP(PartIndex("finger:right"), 0.03).translation().y(), 0.005, 1e-12);
  EXPECT_NEAR(Model().X_GP(PartIndex("finger:left"), 0.03).translation().y(), -0.005, 1e-12);
}

TEST(GripperCollisionTest, PartMaskSkipsTheOtherParts) {
  const auto box = Cube(0.01, {0.0, 0.0, -0.06});

  const std::vector<int> fingers_only =
      Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.02, *box, kFingerParts);

  EXPECT_THAT(fingers_only, IsEmpty());
  EXPECT_FALSE(Model().CollidesWith(Eigen::Isometry3d::Identity(), 0.02, *box, kWristParts));
}

TEST(GripperCollisionTest, PointTestFindsTheSolidHoldingThePoint) {
  const Eigen::Isometry3d X_WG = Pose({0.1, 0.2, 0.3}, {0.2, -0.4, 0.9});

  const auto in_finger =
      Model().PartsContaining(X_WG, kReferenceWidth, X_WG * Eigen::Vector3d(0.0, 0.012, -0.02));
  const auto in_palm =
      Model().PartsContaining(X_WG, kReferenceWidth, X_WG * Eigen::Vector3d(0.02, 0.03, -0.06));
  const auto in_wrist =
      Model().PartsContaining(X_WG, kReferenceWidth, X_WG * Eigen::Vector3d(0.0, 0.02, -0.1));
  const auto between = Model().PartsContaining(X_WG, kReferenceWidth, X_WG.translation());

  EXPECT_THAT(in_finger, ElementsAre(PartIndex("finger:right")));
  EXPECT_THAT(in_palm, ElementsAre(PartIndex("palm:body")));
  EXPECT_THAT(in_wrist, ElementsAre(PartIndex("wrist:adapter")));
  EXPECT_THAT(between, IsEmpty());
}

TEST(GripperCollisionTest, MovingGripperAndObstacleTogetherKeepsTheVerdict) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> offset(-0.03, 0.03);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);

  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d p_GO(offset(rng), offset(rng), offset(rng) - 0.04);
    const Eigen::Isometry3d X_WA =
        Pose({offset(rng), offset(rng), 0.5}, {angle(rng), angle(rng), angle(rng)});
    const auto in_g = Cube(0.008, p_GO);
    const auto moved = MakeFclObject(*MakeFclMesh(MakeBoxMesh(Eigen::Vector3d::Constant(0.008))),
                                     X_WA * Eigen::Translation3d(p_GO));

    EXPECT_EQ(Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.025, *in_g),
              Model().CollidingParts(X_WA, 0.025, *moved))
        << "trial " << trial;
  }
}

TEST(GripperCollisionTest, ConcurrentQueriesAgreeWithSerialOnes) {
  constexpr int kBoxes = 64;
  constexpr int kThreads = 4;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes(kBoxes);
  std::vector<std::vector<int>> serial(kBoxes);
  for (int i = 0; i < kBoxes; ++i) {
    boxes[i] = Cube(0.006, {0.0, -0.03 + 0.001 * i, -0.03});
    serial[i] = Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.02, *boxes[i]);
  }

  std::vector<std::vector<int>> parallel(kBoxes);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = t; i < kBoxes; i += kThreads) {
        parallel[i] = Model().CollidingParts(Eigen::Isometry3d::Identity(), 0.02, *boxes[i]);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();

  EXPECT_EQ(parallel, serial);
}

}  // namespace
}  // namespace fitgrasp
