#include "core/planning/finger_seating.h"

#include <numbers>

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::Pose;

// A 20 mm round part standing along the approach axis (z_G) between two 20 mm square flat pads
// closing along y_G: a pad touches it along one line, and a least-squares fit sinks the pads in.
class FingerSeatingTest : public ::testing::Test {
 protected:
  FingerSeatingTest()
      : gripper_(testing::FlatPadGripper(0.010, 0.040, 0.020)),
        pyramid_(*ScenePyramid::Build(
            testing::SampleMesh(testing::CylinderAlongX(0.010, 0.030), 0.0005,
                                Pose({0, 0, 0}, {0, std::numbers::pi / 2.0, 0})))) {}

  IsfResult FitAt(double y, double width) const {
    return EvaluateFit(gripper_, pyramid_, Pose({0, y, 0}, {0, 0, 0}), width);
  }

  GripperModel gripper_;
  ScenePyramid pyramid_;
};

TEST_F(FingerSeatingTest, SunkPadsMoveOutToWhereTheyTouch) {
  // Pads at y = ±9 mm: 1 mm inside the part on each side.
  const IsfResult sunk = FitAt(0.0, 0.018);
  ASSERT_TRUE(sunk.ok());

  const absl::StatusOr<IsfResult> seated = SeatFingers(gripper_, pyramid_, sunk, {});

  ASSERT_TRUE(seated.ok()) << seated.status();
  EXPECT_NEAR(seated->width, 0.020, 0.0003);
  EXPECT_NEAR(seated->X_CG.translation().y(), 0.0, 0.0002);
  EXPECT_FALSE(seated->width_at_limit);
}

TEST_F(FingerSeatingTest, EachFingerMovesByItsOwnDepth) {
  // Centred 0.5 mm off: the −y pad is 1.5 mm in, the +y pad 0.5 mm.
  const IsfResult sunk = FitAt(0.0005, 0.018);
  ASSERT_TRUE(sunk.ok());

  const absl::StatusOr<IsfResult> seated = SeatFingers(gripper_, pyramid_, sunk, {});

  ASSERT_TRUE(seated.ok()) << seated.status();
  EXPECT_NEAR(seated->width, 0.020, 0.0003);
  EXPECT_NEAR(seated->X_CG.translation().y(), 0.0, 0.0002);
}

TEST_F(FingerSeatingTest, PadsClearOfThePartStayWhereTheyAre) {
  const IsfResult clear = FitAt(0.0, 0.022);
  ASSERT_TRUE(clear.ok());

  const absl::StatusOr<IsfResult> seated = SeatFingers(gripper_, pyramid_, clear, {});

  ASSERT_TRUE(seated.ok()) << seated.status();
  EXPECT_DOUBLE_EQ(seated->width, 0.022);
  EXPECT_TRUE(seated->X_CG.isApprox(clear.X_CG));
}

TEST_F(FingerSeatingTest, SeatingPastTheStrokeIsFlagged) {
  const GripperModel narrow = testing::FlatPadGripper(0.010, 0.019, 0.018);
  const IsfResult sunk = EvaluateFit(narrow, pyramid_, Pose({0, 0, 0}, {0, 0, 0}), 0.018);
  ASSERT_TRUE(sunk.ok());

  const absl::StatusOr<IsfResult> seated = SeatFingers(narrow, pyramid_, sunk, {});

  ASSERT_TRUE(seated.ok()) << seated.status();
  EXPECT_TRUE(seated->width_at_limit);
  EXPECT_LE(seated->width, 0.019);
}

}  // namespace
}  // namespace fitgrasp
