#include "core/planning/planner_overrides.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;

TEST(PlannerOverridesTest, SetsTheNamedFieldsIncludingNestedOnes) {
  PlannerOptions options;

  ASSERT_TRUE(ApplyPlannerOverride("max_grasps=25", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("clusters", 9, &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("approach_distance=0.15", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("align_free_rotation=0", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("side_completion_edge_offset=0.00075", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("side_completion_longest_edge_radius=0.03", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("side_completion_long_edge_radius=0.012", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("side_completion_max_line_rms=0.0005", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("seat_on_round_section=1", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("round_seating_clearance=0.0002", &options).ok());
  ASSERT_TRUE(ApplyPlannerOverride("round_seating_max_rms=0.001", &options).ok());

  EXPECT_EQ(options.max_grasps, 25);
  EXPECT_EQ(options.explorer.clusters, 9);
  EXPECT_DOUBLE_EQ(options.collision.approach_distance, 0.15);
  EXPECT_FALSE(options.align_free_rotation);
  EXPECT_DOUBLE_EQ(options.scene.side_completion.edge_offset, 0.00075);
  EXPECT_DOUBLE_EQ(options.scene.side_completion.longest_edge_fit_radius, 0.03);
  EXPECT_DOUBLE_EQ(options.scene.side_completion.long_edge_fit_radius, 0.012);
  EXPECT_DOUBLE_EQ(options.scene.side_completion.max_line_rms, 0.0005);
  EXPECT_TRUE(options.seat_on_round_section);
  EXPECT_DOUBLE_EQ(options.round_seating.clearance, 0.0002);
  EXPECT_DOUBLE_EQ(options.round_seating.section.max_rms, 0.001);
}

TEST(PlannerOverridesTest, GripperDefaultsApplyInOrderAndNameTheFileOnError) {
  GripperSpec gripper;
  gripper.name = "pads";
  gripper.planner_defaults = {{"side_completion", 1.0, "pads.yaml:30:3"},
                              {"seed_centre_steps", 3.0, "pads.yaml:31:3"}};
  PlannerOptions options;

  ASSERT_TRUE(ApplyGripperPlannerDefaults(gripper, &options).ok());
  EXPECT_TRUE(options.scene.side_completion.enabled);
  EXPECT_EQ(options.explorer.pose.centre_steps, 3);

  gripper.planner_defaults.push_back({"max_grapes", 2.0, "pads.yaml:32:3"});
  const absl::Status s = ApplyGripperPlannerDefaults(gripper, &options);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()),
              HasSubstr("pads.yaml:32:3: gripper 'pads', field 'planner.max_grapes'"));
}

TEST(PlannerOverridesTest, UnknownNameListsTheKnownOnes) {
  PlannerOptions options;

  const absl::Status s = ApplyPlannerOverride("max_grapes=3", &options);

  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("'max_grapes'"));
  EXPECT_THAT(std::string(s.message()), HasSubstr("max_grasps"));
}

TEST(PlannerOverridesTest, BadValuesNameTheOptionAndTheRange) {
  PlannerOptions options;

  const absl::Status fraction = ApplyPlannerOverride("max_grasps=2.5", &options);
  const absl::Status range = ApplyPlannerOverride("min_finger_coverage=1.5", &options);
  const absl::Status flag = ApplyPlannerOverride("align_free_rotation=2", &options);
  const absl::Status syntax = ApplyPlannerOverride("max_grasps", &options);

  EXPECT_THAT(std::string(fraction.message()), HasSubstr("whole number"));
  EXPECT_THAT(std::string(range.message()), HasSubstr("min_finger_coverage"));
  EXPECT_THAT(std::string(flag.message()), HasSubstr("0 or 1"));
  EXPECT_THAT(std::string(syntax.message()), HasSubstr("name=number"));
  EXPECT_EQ(options.max_grasps, PlannerOptions{}.max_grasps);  // Nothing applied.
}

TEST(PlannerOverridesTest, EveryListedOptionIsAccepted) {
  for (const PlannerOverrideInfo& info : ListPlannerOverrides()) {
    PlannerOptions options;
    // One of these is inside every option's range (0/1 flags, counts, metres and radians).
    EXPECT_TRUE(ApplyPlannerOverride(info.name, 1.0, &options).ok() ||
                ApplyPlannerOverride(info.name, 0.01, &options).ok() ||
                ApplyPlannerOverride(info.name, 0.001, &options).ok())
        << info.name;
  }
}

}  // namespace
}  // namespace fitgrasp
