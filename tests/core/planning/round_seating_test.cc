#include "core/planning/round_seating.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/planning/grasp_planner.h"
#include "tests/testing/collision_volume.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::DefaultGripper;
using testing::DefaultVolume;
using testing::Pose;

constexpr double kTableZ = 0.5;

// A shaft of `radius` lying along x on a table, seen from above with 0.5 mm of depth noise
// along the camera's rays (the default gripper's groove is 10 mm in radius).
PointCloud NoisyShaftCloud(double radius) {
  PointCloud cloud = testing::ShaftOnTable(radius, kTableZ, 0.0007);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> depth(0.0, 0.0005);
  for (Eigen::Index i = 0; i < cloud.points.cols(); ++i) cloud.points(2, i) += depth(rng);
  return cloud;
}

PlanningScene NoisyShaft(double radius) {
  return *PlanningScene::Build(NoisyShaftCloud(radius), std::nullopt, std::nullopt);
}

// The default grooves `above` the shaft's axis, 0.4 mm off it across the jaw, at `width`: where
// ISF's fits to a shaft's top stood on the simulated bins (about 1.2 mm above).
IsfResult FitAbove(const PlanningScene& scene, double radius, double width, double above = 0.0012) {
  return EvaluateFit(DefaultGripper(), scene.pyramid(),
                     Pose({0.0, 0.0004, kTableZ - radius - above}, {0, 0, 0}), width);
}

TEST(RoundSeatingTest, AGrooveOnAThinnerShaftIsCentredAndClosedOntoItsCircle) {
  constexpr double kRadius =
      0.008;  // A 16 mm shaft in the 20 mm grooves: they touch at the bottom.
  const PlanningScene scene = NoisyShaft(kRadius);
  const IsfResult fit = FitAbove(scene, kRadius, 0.0150);
  ASSERT_TRUE(fit.ok());

  const std::optional<IsfResult> seated =
      SeatOnRoundSection(DefaultGripper(), FingerExtentOf(DefaultVolume()), scene, fit, {});

  ASSERT_TRUE(seated.has_value());
  ASSERT_TRUE(seated->ok());
  // On the axis, and wide by the clearance (0.3 mm a side) on the 16 mm diameter.
  EXPECT_NEAR(seated->X_CG.translation().y(), 0.0, 0.0003);
  EXPECT_NEAR(seated->X_CG.translation().z(), kTableZ - kRadius, 0.0003);
  EXPECT_NEAR(seated->width, 0.0166, 0.0004);
  EXPECT_FALSE(seated->width_at_limit);
}

TEST(RoundSeatingTest, AGrooveKeptFromComingDownOntoTheAxisIsLeftToTheFit) {
  // Held 1.2 mm above the axis (max_descent 0, the fingertips at the floor's clearance), the
  // jaw would close until the thinner circle meets each groove at its lower end, 3 mm below its
  // bottom, where the faces push the part down out of the jaw: not seated.
  constexpr double kRadius = 0.008;
  const PlanningScene scene = NoisyShaft(kRadius);
  const IsfResult above = FitAbove(scene, kRadius, 0.0150);
  ASSERT_TRUE(above.ok());
  const auto extent = FingerExtentOf(DefaultVolume());

  EXPECT_FALSE(SeatOnRoundSection(DefaultGripper(), extent, scene, above, {}, {}, 0.0).has_value());
  // Moving up onto the axis is never limited: a groove 1.2 mm below it is centred.
  const IsfResult below = FitAbove(scene, kRadius, 0.0150, -0.0012);
  ASSERT_TRUE(below.ok());
  const std::optional<IsfResult> raised =
      SeatOnRoundSection(DefaultGripper(), extent, scene, below, {}, {}, 0.0);
  ASSERT_TRUE(raised.has_value());
  EXPECT_NEAR(raised->X_CG.translation().z(), kTableZ - kRadius, 0.0003);
  EXPECT_NEAR(raised->width, 0.0166, 0.0004);
}

TEST(RoundSeatingTest, AShaftLargerThanTheGrooveIsLeftToTheFit) {
  // 24 mm in the 20 mm grooves: only their upper lips would touch it, out of force closure.
  constexpr double kRadius = 0.012;
  const PlanningScene scene = NoisyShaft(kRadius);
  const IsfResult fit = FitAbove(scene, kRadius, 0.0235);
  ASSERT_TRUE(fit.ok());

  EXPECT_FALSE(SeatOnRoundSection(DefaultGripper(), FingerExtentOf(DefaultVolume()), scene, fit, {})
                   .has_value());
}

TEST(RoundSeatingTest, AFlatTopHasNoCircleToSeatOn) {
  const PlanningScene scene =
      *PlanningScene::Build(testing::BoxOnTable(0.03, 0.008, 0.49, 3), std::nullopt, std::nullopt);
  const IsfResult fit =
      EvaluateFit(DefaultGripper(), scene.pyramid(), Pose({0.0, 0.0, 0.492}, {0, 0, 0}), 0.016);

  EXPECT_FALSE(SeatOnRoundSection(DefaultGripper(), FingerExtentOf(DefaultVolume()), scene, fit, {})
                   .has_value());
}

TEST(RoundSeatingTest, ThePlannerSeatsItsGroovesOnTheShaftsAxis) {
  constexpr double kRadius = 0.008;
  PlanRequest request;
  request.cloud = NoisyShaftCloud(kRadius);
  request.seed = 2;
  request.options.max_grasps = 10;
  request.options.time_budget_s = 30.0;
  request.options.seat_fingers = true;  // As grippers/default.
  request.options.align_to_shaft_axis = true;
  const GraspPlanner planner;
  const auto plain = planner.Plan(DefaultGripper(), DefaultVolume(), request);
  request.options.seat_on_round_section = true;
  const auto seated = planner.Plan(DefaultGripper(), DefaultVolume(), request);
  ASSERT_TRUE(plain.ok()) << plain.status();
  ASSERT_TRUE(seated.ok()) << seated.status();
  ASSERT_GE(seated->grasps.size(), 5u);

  // Distance of a grasp's origin from the shaft's axis (x at y = 0, z = table − radius).
  const auto off_axis = [&](const GraspCandidate& g) {
    const Eigen::Vector3d p = g.X_CG.translation();
    return std::hypot(p.y(), p.z() - (kTableZ - kRadius));
  };
  double plain_worst = 0.0;
  for (const GraspCandidate& g : plain->grasps) plain_worst = std::max(plain_worst, off_axis(g));
  double seated_worst = 0.0;
  for (const GraspCandidate& g : seated->grasps) {
    seated_worst = std::max(seated_worst, off_axis(g));
    EXPECT_NEAR(g.width, 0.0166, 0.0006) << "rank " << g.rank;
  }
  std::printf("plain: %zu grasps, up to %.2f mm off the axis; seated: %zu, up to %.2f mm\n",
              plain->grasps.size(), plain_worst * 1e3, seated->grasps.size(), seated_worst * 1e3);
  EXPECT_LT(seated_worst, 0.0005);
  EXPECT_GT(plain_worst, seated_worst);
}

TEST(RoundSeatingOptionsTest, BadValuesAreErrorsNamingTheValue) {
  EXPECT_TRUE(Validate(RoundSeatingOptions{}).ok());
  const absl::Status move = Validate(RoundSeatingOptions{.max_move = 0.0});
  EXPECT_EQ(move.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(move.message().find("round_seating.max_move must be > 0 m, got 0"), std::string::npos)
      << move.message();
  const absl::Status clearance = Validate(RoundSeatingOptions{.clearance = -0.001});
  EXPECT_NE(clearance.message().find("round_seating.clearance must be >= 0 m, got -0.001"),
            std::string::npos)
      << clearance.message();
  RoundSeatingOptions rms;
  rms.section.max_rms = 0.0;
  EXPECT_NE(Validate(rms).message().find("round_seating.section.max_rms"), std::string::npos)
      << Validate(rms).message();
}

}  // namespace
}  // namespace fitgrasp
