#include "core/evaluation/grasp_lines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;

constexpr double kTolerance = 1e-12;

const char kTwoGrasps[] =
    R"({"position": [0.01, 0.02, 0.5], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.02, )"
    R"("fit_error": 0.0003, "collision_free": true, "score": 0.9, "rank": 1, "extra": "x"})"
    "\n\n"
    R"({"position": [0, 0, 0.4], "quaternion_wxyz": [0, 0, 0, 1], "width": 0.015})"
    "\n"
    R"({"summary": {"grasps": 2, "plan_ms": 12.5}})"
    "\n";

TEST(GraspLinesTest, ParsesGraspsAndSkipsBlankAndSummaryLines) {
  const auto grasps = ParseGraspLines(kTwoGrasps, "plan.jsonl");

  ASSERT_TRUE(grasps.ok()) << grasps.status();
  ASSERT_EQ(grasps->size(), 2u);
  EXPECT_EQ((*grasps)[0].line, 1);
  EXPECT_EQ((*grasps)[1].line, 3);
  EXPECT_NEAR((*grasps)[0].X_CG.translation().y(), 0.02, kTolerance);
  EXPECT_NEAR((*grasps)[1].X_CG.linear()(0, 0), -1.0, kTolerance);  // 180° about z.
  EXPECT_EQ((*grasps)[0].rank, 1);
  EXPECT_EQ((*grasps)[0].collision_free, true);
  EXPECT_FALSE((*grasps)[1].fit_error.has_value());
}

TEST(GraspLinesTest, MalformedLineIsReportedWithItsNumber) {
  const std::string text = std::string(kTwoGrasps) + "{\"position\": [0, 0\n";

  const auto grasps = ParseGraspLines(text, "plan.jsonl");

  EXPECT_EQ(grasps.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(grasps.status().message(), HasSubstr("plan.jsonl:5: not valid JSON"));
}

TEST(GraspLinesTest, RejectsNonUnitQuaternion) {
  const auto grasps = ParseGraspLines(
      R"({"position": [0, 0, 0.4], "quaternion_wxyz": [0.5, 0, 0, 0], "width": 0.02})", "g");

  EXPECT_EQ(grasps.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(grasps.status().message(), HasSubstr("g:1: field 'quaternion_wxyz' is not a unit"));
}

TEST(GraspLinesTest, RejectsNanPrintedAsNull) {
  const auto grasps = ParseGraspLines(
      R"({"position": [0, null, 0.4], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.02})", "g");

  EXPECT_EQ(grasps.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(grasps.status().message(), HasSubstr("field 'position[1]' is null"));
}

TEST(GraspLinesTest, RejectsMissingOrBadWidth) {
  const auto missing =
      ParseGraspLines(R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0]})", "g");
  const auto negative = ParseGraspLines(
      R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0], "width": -0.01})", "g");

  EXPECT_THAT(missing.status().message(), HasSubstr("field 'width' is missing"));
  EXPECT_THAT(negative.status().message(), HasSubstr("field 'width' must be > 0 m"));
}

TEST(GraspLinesTest, RejectsWrongArrayLengthAndNonObjects) {
  const auto short_position = ParseGraspLines(
      R"({"position": [0, 0], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.02})", "g");
  const auto array = ParseGraspLines("[1, 2, 3]", "g");

  EXPECT_THAT(short_position.status().message(), HasSubstr("array of 3 numbers"));
  EXPECT_THAT(array.status().message(), HasSubstr("expected a JSON object per line"));
}

TEST(GraspLinesTest, ReadsThePregraspWidthAndRejectsANonPositiveOne) {
  const auto good = ParseGraspLines(R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0], )"
                                    R"("width": 0.02, "pregrasp_width": 0.03})",
                                    "g");
  const auto bad = ParseGraspLines(R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0], )"
                                   R"("width": 0.02, "pregrasp_width": 0})",
                                   "g");
  // Below the width is fine: an internal grip approaches with its fingers closed.
  const auto closed =
      ParseGraspLines(R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0], )"
                      R"("width": 0.02, "pregrasp_width": 0.015})",
                      "g");

  ASSERT_TRUE(good.ok()) << good.status();
  EXPECT_EQ(good->front().pregrasp_width, 0.03);
  ASSERT_TRUE(closed.ok()) << closed.status();
  EXPECT_EQ(closed->front().pregrasp_width, 0.015);
  EXPECT_THAT(bad.status().message(), HasSubstr("field 'pregrasp_width' (0 m) must be > 0"));
}

TEST(GraspLinesTest, ReadsTheGrippersNameAndRejectsOneThatIsNotAName) {
  const auto named =
      ParseGraspLines(R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0], )"
                      R"("width": 0.02, "gripper": "pin"})",
                      "g");
  const auto number =
      ParseGraspLines(R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0], )"
                      R"("width": 0.02, "gripper": 3})",
                      "g");
  const auto empty =
      ParseGraspLines(R"({"position": [0, 0, 0.4], "quaternion_wxyz": [1, 0, 0, 0], )"
                      R"("width": 0.02, "gripper": ""})",
                      "g");

  ASSERT_TRUE(named.ok()) << named.status();
  EXPECT_EQ(named->front().gripper, "pin");
  EXPECT_FALSE(ParseGraspLines(kTwoGrasps, "g")->front().gripper.has_value());
  EXPECT_THAT(number.status().message(),
              HasSubstr("g:1: field 'gripper' must be a gripper's name"));
  EXPECT_THAT(empty.status().message(), HasSubstr("field 'gripper' must be a gripper's name"));
}

TEST(GraspLinesTest, MissingFileIsNotFound) {
  const auto grasps = LoadGraspLines("/nonexistent/grasps.jsonl");

  EXPECT_EQ(grasps.status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace fitgrasp
