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
  v1::GraspCandidate message;

  ToProto(g, 5, &message);
  const GraspCandidate back = FromProto(message);

  EXPECT_EQ(message.index(), 5);
  EXPECT_TRUE(back.X_CG.isApprox(g.X_CG, 1e-12));
  EXPECT_EQ(back.width, g.width);
  EXPECT_EQ(back.correspondences, g.correspondences);
  EXPECT_FALSE(back.reachable);
  EXPECT_FALSE(back.clear_approach);
  EXPECT_EQ(back.seed_index, 17);
  EXPECT_EQ(back.found_after_s, 0.123);
  EXPECT_EQ(back.family_tilt, 0.35);
  EXPECT_EQ(back.family_slide, 0.012);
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

TEST(ProtoConvertTest, RankingNamingAMissingGraspIsAnError) {
  v1::PlanSummary summary;
  summary.add_ranking(3);

  EXPECT_THAT(FromProto(summary, std::vector<GraspCandidate>(2)),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("names grasp 3")));
}

}  // namespace
}  // namespace fitgrasp::convert
