#include "core/collision/sweep_schedule.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

using ::testing::DoubleNear;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

TEST(SweepScheduleTest, TheApproachIsSteppedBackToItsFullDistance) {
  const SweepSchedule ten_cm = MakeSweepSchedule(0.1, 0.002, 0.024, 0.020);
  ASSERT_EQ(ten_cm.approach_offsets.size(), 50u);
  EXPECT_DOUBLE_EQ(ten_cm.approach_offsets.front(), 0.002);  // The grasp itself is not listed.
  EXPECT_DOUBLE_EQ(ten_cm.approach_offsets.back(), 0.1);

  // A distance that is not a whole number of steps still ends on it.
  EXPECT_THAT(
      MakeSweepSchedule(0.005, 0.002, 0.024, 0.020).approach_offsets,
      ElementsAre(DoubleNear(0.002, 1e-12), DoubleNear(0.004, 1e-12), DoubleNear(0.005, 1e-12)));
  EXPECT_THAT(MakeSweepSchedule(0.0, 0.002, 0.024, 0.020).approach_offsets, IsEmpty());
}

TEST(SweepScheduleTest, AnExternalJawClosesFromOpenInStepsOfTwiceTheFingerStep) {
  // 30 -> 20 mm, each finger 2 mm a step: 30, 26, 22 (20 is the grasp, tested there).
  EXPECT_THAT(
      MakeSweepSchedule(0.1, 0.002, 0.030, 0.020).closing_widths,
      ElementsAre(DoubleNear(0.030, 1e-12), DoubleNear(0.026, 1e-12), DoubleNear(0.022, 1e-12)));
  // Less than one step: the open jaw alone.
  EXPECT_THAT(MakeSweepSchedule(0.1, 0.002, 0.0225, 0.020).closing_widths,
              ElementsAre(DoubleNear(0.0225, 1e-12)));
}

TEST(SweepScheduleTest, AnInternalJawOpensFromNarrowTowardItsWidth) {
  // Bore blades: in at 9 mm, gripping at 16 mm.
  EXPECT_THAT(MakeSweepSchedule(0.1, 0.002, 0.009, 0.016, -1.0).closing_widths,
              ElementsAre(DoubleNear(0.009, 1e-12), DoubleNear(0.013, 1e-12)));
  // The same widths read as an external grip would not close at all.
  EXPECT_THAT(MakeSweepSchedule(0.1, 0.002, 0.009, 0.016).closing_widths, IsEmpty());
}

TEST(SweepScheduleTest, ABadStepOrAJawThatDoesNotMoveGivesNothingToSweep) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double step : {0.0, -0.002, nan}) {
    const SweepSchedule s = MakeSweepSchedule(0.1, step, 0.030, 0.020);
    EXPECT_THAT(s.approach_offsets, IsEmpty()) << step;
    EXPECT_THAT(s.closing_widths, IsEmpty()) << step;
  }
  EXPECT_THAT(MakeSweepSchedule(0.1, 0.002, 0.020, 0.020).closing_widths, IsEmpty());
  EXPECT_THAT(MakeSweepSchedule(nan, 0.002, 0.030, 0.020).approach_offsets, IsEmpty());
}

}  // namespace
}  // namespace fitgrasp
