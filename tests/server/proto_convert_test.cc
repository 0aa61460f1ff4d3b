#include <cmath>
#include <cstring>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "proto/convert/convert.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp::convert {
namespace {

using ::testing::HasSubstr;
using testing::IsOk;
using testing::StatusIs;

constexpr int kLimit = 1'000'000;

std::string PackedPoints(const std::vector<float>& xyz) {
  std::string bytes(xyz.size() * sizeof(float), '\0');
  std::memcpy(bytes.data(), xyz.data(), bytes.size());
  return bytes;
}

TEST(ProtoConvertTest, CloudRoundTripKeepsPointsAtFloatPrecision) {
  PointCloud cloud = testing::ShaftOnTable();
  cloud.sensor_origin = Eigen::Vector3d(0.1, -0.2, 0.0);
  cloud.frame_id = "camera_left";
  v1::PointCloud message;

  ToProto(cloud, &message);
  const auto back = CloudFromProto(message, kLimit);

  ASSERT_THAT(back, IsOk());
  EXPECT_EQ(message.points_xyz().size(), 12u * static_cast<size_t>(cloud.size()));
  EXPECT_TRUE(back->points.isApprox(RoundToWirePrecision(cloud).points, 0.0));
  EXPECT_LT((back->points - cloud.points).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_TRUE(back->has_normals());
  EXPECT_EQ(back->frame_id, "camera_left");
  EXPECT_TRUE(back->sensor_origin->isApprox(*cloud.sensor_origin));
}

TEST(ProtoConvertTest, ShapeErrorsNameTheField) {
  v1::PointCloud empty;
  v1::PointCloud ragged;
  ragged.set_points_xyz(std::string(13, '\0'));
  v1::PointCloud big;
  big.set_points_xyz(std::string(12 * 11, '\0'));
  v1::PointCloud normals = big;
  normals.set_normals_xyz(std::string(12, '\0'));
  v1::PointCloud organized = big;
  organized.set_width(5);
  organized.set_height(2);

  EXPECT_THAT(CheckCloudShape(empty, kLimit),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("cloud has no points")));
  EXPECT_THAT(CheckCloudShape(ragged, kLimit),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("not a multiple of 12")));
  EXPECT_THAT(CheckCloudShape(big, 10),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       HasSubstr("11 points; this server's limit is 10")));
  EXPECT_THAT(CheckCloudShape(normals, kLimit),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("cloud.normals_xyz")));
  EXPECT_THAT(CheckCloudShape(organized, kLimit),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("5 x 2 = 10")));
}

TEST(ProtoConvertTest, NonFinitePointsAreNamedByIndex) {
  v1::PointCloud message;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  message.set_points_xyz(PackedPoints({0, 0, 1, 0, nan, 1, 0, 0, 1}));
  v1::PointCloud infinite;
  infinite.set_points_xyz(PackedPoints({0, 0, 1, 0, 0, 1, 0, 0, inf}));

  EXPECT_THAT(CloudFromProto(message, kLimit), StatusIs(absl::StatusCode::kInvalidArgument,
                                                        HasSubstr("cloud point 1 is not finite")));
  EXPECT_THAT(CloudFromProto(infinite, kLimit), StatusIs(absl::StatusCode::kInvalidArgument,
                                                         HasSubstr("cloud point 2 is not finite")));
}

TEST(ProtoConvertTest, BoxesMustBeOrderedAndFinite) {
  v1::AlignedBox box;
  box.mutable_min()->set_x(1.0);
  v1::AlignedBox nan_box;
  nan_box.mutable_max()->set_y(std::nan(""));

  EXPECT_THAT(BoxFromProto(box, "roi"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("roi.min must be <= max")));
  EXPECT_THAT(BoxFromProto(nan_box, "roi"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("roi is not finite")));
}

TEST(ProtoConvertTest, PoseRoundTripAndBadQuaternion) {
  const Eigen::Isometry3d X = testing::Pose({0.1, 0.2, 0.3}, {0.4, -0.5, 0.6});
  v1::Pose message;
  ToProto(X, &message);
  v1::Pose scaled = message;
  scaled.mutable_orientation()->set_w(2.0);

  const auto back = PoseFromProto(message, "pose");

  ASSERT_THAT(back, IsOk());
  EXPECT_TRUE(back->isApprox(X, 1e-12));
  EXPECT_THAT(PoseFromProto(scaled, "bin.x_cb"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("bin.x_cb.orientation")));
}

TEST(ProtoConvertTest, RequestRoundTripKeepsEveryField) {
  ServicePlanRequest request;
  request.gripper = "default";
  request.cloud = testing::TableOnly();
  request.roi_C = AlignedBox{{-0.1, -0.1, 0.3}, {0.1, 0.1, 0.6}};
  request.bin = BinModel{};
  request.max_grasps = 3;
  request.explorer = ExplorerChoice::kBaseline;
  request.seed = 42;
  request.overrides.time_budget_s = 1.5;
  request.overrides.approach_axis_C = Eigen::Vector3d(0, 0, 1);
  request.overrides.batch_size = 8;
  request.overrides.by_name = {{"clusters", 12}};
  v1::PlanRequest message;

  ToProto(request, &message);
  const auto back = FromProto(message, kLimit);

  ASSERT_THAT(back, IsOk());
  EXPECT_EQ(back->gripper, "default");
  EXPECT_EQ(back->cloud.size(), request.cloud.size());
  EXPECT_TRUE(back->roi_C->max.isApprox(request.roi_C->max));
  EXPECT_TRUE(back->bin.has_value());
  EXPECT_EQ(back->max_grasps, 3);
  EXPECT_EQ(back->explorer, ExplorerChoice::kBaseline);
  EXPECT_EQ(back->seed, 42u);
  EXPECT_EQ(back->overrides.time_budget_s, 1.5);
  EXPECT_EQ(back->overrides.batch_size, 8);
  EXPECT_FALSE(back->overrides.max_isf_runs.has_value());
  EXPECT_EQ(back->overrides.by_name, request.overrides.by_name);
  EXPECT_TRUE(back->tool_set.empty());
}

TEST(ProtoConvertTest, ToolSetRoundTripKeepsTheGrippersInOrder) {
  ServicePlanRequest request;
  request.cloud = testing::TableOnly();
  request.tool_set = {"plate", "default", "pin"};
  v1::PlanRequest message;

  ToProto(request, &message);
  const auto back = FromProto(message, kLimit);

  ASSERT_THAT(back, IsOk());
  EXPECT_EQ(message.tool_set_size(), 3);
  EXPECT_EQ(back->tool_set, request.tool_set);
  EXPECT_TRUE(back->gripper.empty());
}

TEST(ProtoConvertTest, OverridesChangeOnlyTheFieldsThatAreSet) {
  PlannerOverrides overrides;
  overrides.voxel = 0.002;
  overrides.max_isf_runs = 7;
  overrides.by_name = {{"clusters", 5}, {"max_isf_runs", 9}};
  const PlannerOptions base;

  const auto o = ApplyOverrides(base, overrides, 4);

  ASSERT_THAT(o, IsOk());
  EXPECT_EQ(o->scene.voxel, 0.002);
  EXPECT_EQ(o->max_isf_runs, 9);  // by_name comes last.
  EXPECT_EQ(o->explorer.clusters, 5);
  EXPECT_EQ(o->max_grasps, 4);
  EXPECT_EQ(o->time_budget_s, base.time_budget_s);
  EXPECT_EQ(o->dedup_angle, base.dedup_angle);
}

TEST(ProtoConvertTest, UnknownOptionNameIsNamed) {
  PlannerOverrides overrides;
  overrides.by_name = {{"warp_speed", 9}};

  EXPECT_THAT(ApplyOverrides(PlannerOptions{}, overrides),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("'warp_speed'")));
}

TEST(ProtoConvertTest, GraspRoundTripIsExact) {
  GraspCandidate g;
  g.X_CG = testing::Pose({0.01, 0.02, 0.5}, {0.0, 3.0, 0.1});
  g.width = 0.0201;
  g.fit_error = 2e-7;
  g.correspondences = {12, 14};
  g.collision_free = true;
  g.reachable = false;
  g.clear_approach = false;
  g.score = 0.83;
  g.seed_index = 17;
  g.found_after_s = 0.123;
  g.family_tilt = 0.35;
  g.family_slide = 0.012;
  g.virtual_support = 0.75;
  v1::GraspCandidate message;

  ToProto(g, 5, "pin", &message);
  const GraspCandidate back = FromProto(message);

  EXPECT_EQ(message.index(), 5);
  EXPECT_EQ(message.gripper(), "pin");
  EXPECT_TRUE(back.X_CG.isApprox(g.X_CG, 1e-12));
  EXPECT_EQ(back.width, g.width);
  EXPECT_EQ(back.correspondences, g.correspondences);
  EXPECT_FALSE(back.reachable);
  EXPECT_FALSE(back.clear_approach);
  EXPECT_EQ(back.seed_index, 17);
  EXPECT_EQ(back.found_after_s, 0.123);
  EXPECT_EQ(back.family_tilt, 0.35);
  EXPECT_EQ(back.family_slide, 0.012);
  EXPECT_EQ(back.virtual_support, 0.75);
}

TEST(ProtoConvertTest, SummaryRanksTheStreamedGrasps) {
  std::vector<GraspCandidate> found(5);
  for (int i = 0; i < 3; ++i) found[static_cast<size_t>(i)].seed_index = 10 + i;
  found[3].seed_index = 10;  // Another member of seed 10's free-rotation family.
  found[3].family_tilt = -0.35;
  found[4].seed_index = 10;  // A member slid along seed 10's fit: same tilt, moved.
  found[4].family_slide = 0.006;
  found[4].X_CG.translation().x() += 0.006;
  const std::vector<GraspCandidate> ranked = {found[2], found[3], found[0], found[4], found[1]};
  PlanReply reply;
  reply.request_id = "r-1";
  reply.ranking = RankingByFoundOrder(found, ranked);
  reply.result.grasps = ranked;
  reply.result.first_grasp_ms = 12.5;
  v1::PlanSummary summary;

  ToProto(reply, &summary);
  const auto back = FromProto(summary, found);

  ASSERT_THAT(back, IsOk());
  EXPECT_EQ(reply.ranking, (std::vector<int>{2, 3, 0, 4, 1}));
  ASSERT_EQ(back->result.grasps.size(), 5u);
  EXPECT_EQ(back->result.grasps[0].seed_index, 12);
  EXPECT_EQ(back->result.grasps[1].family_tilt, -0.35);
  EXPECT_EQ(back->result.grasps[2].rank, 2);
  EXPECT_EQ(back->result.grasps[3].family_slide, 0.006);
  EXPECT_DOUBLE_EQ(back->result.first_grasp_ms, 12.5);
  EXPECT_EQ(back->request_id, "r-1");
}

TEST(ProtoConvertTest, AGraspsGripperBecomesItsPositionInTheToolSet) {
  const std::vector<std::string> tools = {"default", "pin", "plate"};
  v1::GraspCandidate message;
  ToProto(GraspCandidate{}, 0, "plate", &message);
  v1::GraspCandidate stranger = message;
  stranger.set_gripper("vacuum_cup");

  const auto in_set = FromProto(message, tools);
  const auto one_gripper = FromProto(message, {});

  ASSERT_THAT(in_set, IsOk());
  EXPECT_EQ(in_set->tool, 2);
  ASSERT_THAT(one_gripper, IsOk());
  EXPECT_EQ(one_gripper->tool, 0);
  EXPECT_THAT(FromProto(stranger, tools),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("'vacuum_cup'")));
}

// Each tool of a set numbers its own seeds: the same seed and pose of two tools are two grasps.
TEST(ProtoConvertTest, RankingTellsTheToolsOfASetApart) {
  std::vector<GraspCandidate> found(2);
  found[0].seed_index = found[1].seed_index = 4;
  found[1].tool = 1;

  const std::vector<int> ranking = RankingByFoundOrder(found, {found[1], found[0]});

  EXPECT_EQ(ranking, (std::vector<int>{1, 0}));
}

TEST(ProtoConvertTest, ToolSetSummaryRoundTripKeepsEachGrippersPlan) {
  PlanReply reply;
  reply.gripper = "flat_pad,plate";
  reply.per_gripper = {{"flat_pad", 1, 80, "isf_budget", 0.25},
                       {"plate", 6, 31, "max_grasps", 0.5}};
  v1::PlanResponse response;
  ToProto(reply, response.mutable_summary());
  ToProto(GraspCandidate{}, 3, "plate", response.add_grasps());
  ToProto(GraspCandidate{}, 0, "flat_pad", response.add_grasps());

  const auto back = FromProto(response);

  ASSERT_THAT(back, IsOk());
  EXPECT_EQ(back->gripper, "flat_pad,plate");
  EXPECT_EQ(back->tools, (std::vector<std::string>{"flat_pad", "plate"}));
  ASSERT_EQ(back->per_gripper.size(), 2u);
  EXPECT_EQ(back->per_gripper[1].gripper, "plate");
  EXPECT_EQ(back->per_gripper[1].grasps, 6);
  EXPECT_EQ(back->per_gripper[0].isf_runs, 80);
  EXPECT_EQ(back->per_gripper[0].stop_reason, "isf_budget");
  EXPECT_EQ(back->per_gripper[1].plan_s, 0.5);
  ASSERT_EQ(back->result.grasps.size(), 2u);
  EXPECT_EQ(back->result.grasps[0].tool, 1);
  EXPECT_EQ(back->result.grasps[1].tool, 0);
}

TEST(ProtoConvertTest, OneGrippersReplyNamesItsOneTool) {
  v1::PlanResponse response;
  response.mutable_summary()->set_gripper("default");
  ToProto(GraspCandidate{}, 0, "default", response.add_grasps());

  const auto back = FromProto(response);

  ASSERT_THAT(back, IsOk());
  EXPECT_EQ(back->tools, (std::vector<std::string>{"default"}));
  EXPECT_TRUE(back->per_gripper.empty());
  EXPECT_EQ(back->result.grasps.at(0).tool, 0);
}

TEST(ProtoConvertTest, ToolSetReplyAddsTheToolsCounts) {
  ToolSetPlanResult set;
  set.per_tool.resize(2);
  set.per_tool[0].isf_runs = 5;
  set.per_tool[0].rejections = {{"width_limit", 2}};
  set.per_tool[0].scene_points = 900;
  set.per_tool[0].prepare_ms = 3.0;
  set.per_tool[1].grasps.resize(2);
  set.per_tool[1].rejections = {{"width_limit", 1}, {"isf:diverged", 4}};
  set.per_tool[1].scene_points = 800;
  set.per_tool[1].prepare_ms = 2.0;
  set.per_tool[1].total_ms = 40.0;
  set.shared_prepare_ms = 1.0;
  set.grasps.resize(1);
  set.grasps[0].family_tilt = 0.35;

  const PlanReply reply = ToolSetReply(set, {"bore", "default"});

  EXPECT_EQ(reply.gripper, "bore,default");
  EXPECT_EQ(reply.result.rejections.at("width_limit"), 3);
  EXPECT_EQ(reply.result.rejections.at("isf:diverged"), 4);
  EXPECT_EQ(reply.result.scene_points, 900);
  EXPECT_DOUBLE_EQ(reply.result.prepare_ms, 6.0);
  EXPECT_EQ(reply.result.tilted_grasps, 1);
  ASSERT_EQ(reply.per_gripper.size(), 2u);
  EXPECT_EQ(reply.per_gripper[1].gripper, "default");
  EXPECT_EQ(reply.per_gripper[1].grasps, 2);
  EXPECT_DOUBLE_EQ(reply.per_gripper[1].plan_s, 0.040);
}

TEST(ProtoConvertTest, ServerLimitsCarryTheToolSetLimit) {
  v1::ServerLimits message;

  ToProto(ServerLimits{.max_tool_set = 8}, &message);

  EXPECT_EQ(message.max_tool_set(), 8);
  EXPECT_EQ(FromProto(message).max_tool_set, 8);
}

TEST(ProtoConvertTest, RankingNamingAMissingGraspIsAnError) {
  v1::PlanSummary summary;
  summary.add_ranking(3);

  EXPECT_THAT(FromProto(summary, std::vector<GraspCandidate>(2)),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("names grasp 3")));
}

}  // namespace
}  // namespace fitgrasp::convert
