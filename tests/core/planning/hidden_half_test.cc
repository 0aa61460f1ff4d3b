#include "core/planning/hidden_half.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/planning/grasp_planner.h"
#include "tests/testing/collision_volume.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::DefaultVolume;
using testing::Pose;

constexpr double kTableZ = 0.5;
constexpr double kWaistRadius = 0.012;   // |x| < kWaistHalf
constexpr double kCollarRadius = 0.013;  // kWaistHalf < |x| < kPartHalf
constexpr double kWaistHalf = 0.012;
constexpr double kPartHalf = 0.025;
constexpr double kAxisZ = kTableZ - kCollarRadius;  // The collars rest on the table.
// The jaw closed on the waist as the planner's fits on the simulated couplings close, seated
// 0.35 mm out on each side (24.7 mm).
constexpr double kWidth = 0.0247;

// What a camera at the origin looking down +z sees of a pipe coupling lying on a table along x:
// a 24 mm waist between two 26 mm collars, its upper side only, and the table around it.
PointCloud CouplingOnTable() {
  std::vector<Eigen::Vector3d> p, n;
  constexpr double kSpacing = 0.0007;
  for (double x = -kPartHalf; x <= kPartHalf; x += kSpacing) {
    const double r = std::abs(x) < kWaistHalf ? kWaistRadius : kCollarRadius;
    const int steps = static_cast<int>(2.0 * M_PI * r / kSpacing);
    for (int k = 0; k < steps; ++k) {
      const double a = 2.0 * M_PI * k / steps;
      const Eigen::Vector3d normal(0.0, std::cos(a), std::sin(a));
      const Eigen::Vector3d q = Eigen::Vector3d(x, 0.0, kAxisZ) + r * normal;
      if (normal.dot(-q) <= 0.0) continue;  // Faces away from the camera.
      p.push_back(q);
      n.push_back(normal);
    }
  }
  for (double x = -0.06; x <= 0.06; x += 0.001) {
    for (double y = -0.06; y <= 0.06; y += 0.001) {
      if (std::abs(x) <= kPartHalf && std::abs(y) < kCollarRadius) continue;  // Under the part.
      p.emplace_back(x, y, kTableZ);
      n.emplace_back(0.0, 0.0, -1.0);
    }
  }
  PointCloud cloud = testing::CloudFrom(p, n);
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  return cloud;
}

class HiddenHalfTest : public ::testing::Test {
 protected:
  HiddenHalfTest() : scene_(*PlanningScene::Build(CouplingOnTable(), std::nullopt, std::nullopt)) {}

  // The default gripper closed on the waist (24 mm) at its axis, `x` along the part from the
  // waist's middle, coming straight down.
  static Eigen::Isometry3d GraspAt(double x) { return Pose({x, 0.0, kAxisZ}, {0, 0, 0}); }

  CollisionVerdict Hidden(double x) const {
    return CheckHiddenHalf(DefaultVolume(), scene_, GraspAt(x), kWidth, {.enabled = true});
  }

  PlanningScene scene_;
};

TEST(FitRoundSectionTest, RecoversANoisyArcSeenFromAbove) {
  // A 150° arc of a 10 mm circle about (y, z) = (1, 2) mm, 0.2 mm noise, 5 % flying pixels.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.0002);
  std::uniform_real_distribution<double> fly(-0.005, 0.005);
  Eigen::Matrix3Xd points(3, 400);
  for (int i = 0; i < 400; ++i) {
    const double a = (-75.0 + 150.0 * i / 399.0) * M_PI / 180.0;  // From −z (up).
    const double r = 0.010 + (i % 20 == 0 ? fly(rng) : noise(rng));
    points.col(i) << 0.0, 0.001 + r * std::sin(a), 0.002 - r * std::cos(a);
  }

  const std::optional<RoundSection> s = FitRoundSection(points);

  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->centre_yz.x(), 0.001, 0.0002);
  EXPECT_NEAR(s->centre_yz.y(), 0.002, 0.0002);
  EXPECT_NEAR(s->radius, 0.010, 0.0002);
  EXPECT_LT(s->rms, 0.0003);  // The flying pixels were trimmed.
  EXPECT_NEAR(s->arc, 150.0 * M_PI / 180.0, 0.05);
}

TEST_F(HiddenHalfTest, FingertipsClosingIntoTheHiddenHalfCollide) {
  // Closed 1 mm narrower than the 24 mm waist, the fingertips' inner faces (3-4.5 mm below the
  // axis) stand at |y| = 11.04 mm, up to 0.6 mm inside the waist's hidden lower half.
  const CollisionVerdict squeezed =
      CheckHiddenHalf(DefaultVolume(), scene_, GraspAt(0.0), 0.023, {.enabled = true});

  EXPECT_FALSE(squeezed.collision_free);
  EXPECT_EQ(squeezed.phase, "hidden");
  EXPECT_EQ(squeezed.part.rfind("finger:", 0), 0u) << squeezed.part;
  // The scene holds no point there. Its own test, with the allowance the planner grows on a
  // stereo cloud (5 x 0.4 mm), passes the grasp: the waist's top, 0.5-1.1 mm into the groove
  // and its upper lip, is contact.
  EXPECT_TRUE(scene_.obstacles()
                  .Check(DefaultVolume(), GraspAt(0.0), 0.023, {.contact_allowance = 0.002})
                  .collision_free);
}

TEST_F(HiddenHalfTest, FingersAtTheWaistsWidthAreFree) {
  EXPECT_TRUE(Hidden(0.0).collision_free);
  EXPECT_TRUE(Hidden(0.001).collision_free);
  EXPECT_TRUE(Hidden(-0.002).collision_free);
}

TEST_F(HiddenHalfTest, FingersReachingOverACollarCollide) {
  // 5 mm off the waist's middle the 20 mm-long fingers reach 3 mm over a collar, whose hidden
  // side their tips close into by 0.3 mm.
  const CollisionVerdict over = Hidden(0.005);

  EXPECT_FALSE(over.collision_free);
  EXPECT_EQ(over.phase, "hidden");
}

TEST_F(HiddenHalfTest, OffByDefault) {
  EXPECT_TRUE(CheckHiddenHalf(DefaultVolume(), scene_, GraspAt(0.005), kWidth, {}).collision_free);
}

TEST_F(HiddenHalfTest, ThePlannerKeepsOnlyGraspsTheHiddenHalfPasses) {
  // Strict (no contact allowance), so that some of the plain plan's grasps on the coupling fail
  // it: the test then shows the planner applies the check.
  const HiddenHalfOptions strict = {.enabled = true, .contact_allowance = 0.0};
  PlanRequest request;
  request.cloud = CouplingOnTable();
  request.seed = 3;
  request.options.max_grasps = 10;
  request.options.time_budget_s = 30.0;
  request.options.seat_fingers = true;  // As grippers/default.
  const GraspPlanner planner;
  const auto plain = planner.Plan(testing::DefaultGripper(), DefaultVolume(), request);
  request.options.hidden_half = strict;
  const auto checked = planner.Plan(testing::DefaultGripper(), DefaultVolume(), request);
  ASSERT_TRUE(plain.ok()) << plain.status();
  ASSERT_TRUE(checked.ok()) << checked.status();

  auto failing = [&](const PlanResult& r) {
    int n = 0;
    for (const GraspCandidate& g : r.grasps) {
      n += CheckHiddenHalf(DefaultVolume(), scene_, g.X_CG, g.width, strict).collision_free ? 0 : 1;
    }
    return n;
  };
  int hidden_rejections = 0;
  for (const auto& [reason, count] : checked->rejections) {
    if (reason.rfind("collision:hidden:", 0) == 0) hidden_rejections += count;
  }
  std::printf("plain: %zu grasps, %d failing the hidden half; checked: %zu grasps, %d rejected\n",
              plain->grasps.size(), failing(*plain), checked->grasps.size(), hidden_rejections);
  EXPECT_GT(failing(*plain), 0);
  EXPECT_EQ(failing(*checked), 0);
  EXPECT_GT(hidden_rejections, 0);
  EXPECT_FALSE(checked->grasps.empty());
}

TEST(HiddenHalfBoxTest, AFlatTopHasNoRoundSection) {
  // A 24 mm-wide box's top face between the fingers: no circle fits it, nothing is mirrored.
  const PlanningScene scene =
      *PlanningScene::Build(testing::BoxOnTable(0.03, 0.012, 0.49, 3), std::nullopt, std::nullopt);
  const CollisionVerdict v = CheckHiddenHalf(
      DefaultVolume(), scene, Pose({0.0, 0.0, 0.49}, {0, 0, 0}), kWidth, {.enabled = true});

  EXPECT_TRUE(v.collision_free);
}

TEST(HiddenHalfOptionsTest, BadValuesAreErrorsNamingTheValue) {
  EXPECT_TRUE(Validate(HiddenHalfOptions{}).ok());
  const absl::Status few = Validate(HiddenHalfOptions{.min_points = 2});
  EXPECT_EQ(few.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(few.message().find("hidden_half.min_points must be >= 3, got 2"), std::string::npos)
      << few.message();
  const absl::Status ratio =
      Validate(HiddenHalfOptions{.min_radius_to_width = 0.6, .max_radius_to_width = 0.5});
  EXPECT_NE(ratio.message().find("max_radius_to_width"), std::string::npos) << ratio.message();
  const absl::Status allowance = Validate(HiddenHalfOptions{.contact_allowance = -0.001});
  EXPECT_NE(allowance.message().find("contact_allowance must be >= 0 m, got -0.001"),
            std::string::npos)
      << allowance.message();
}

}  // namespace
}  // namespace fitgrasp
