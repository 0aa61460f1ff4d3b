#pragma once

// The one mapping between the fitgrasp.v1 messages and the C++ types (core types and
// proto/convert/service_types.h), used by server/ and client/. Decoding checks what the wire
// format allows but the types do not (byte lengths, finiteness, ordered boxes, unit quaternions);
// the planner validates the meaning. Every error is kInvalidArgument and names the field.

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"
#include "core/planning/bin_model.h"
#include "core/planning/grasp_candidate.h"
#include "fitgrasp/v1/grasp_planner_service.pb.h"
#include "fitgrasp/v1/types.pb.h"
#include "proto/convert/service_types.h"

namespace fitgrasp::convert {

// --- geometry ----------------------------------------------------------------------------------

Eigen::Vector3d FromProto(const v1::Vector3& v);
void ToProto(const Eigen::Vector3d& v, v1::Vector3* out);

/// kInvalidArgument naming `field` when a value is not finite or the quaternion's norm is not
/// within 1e-3 of 1 (it is normalised otherwise).
absl::StatusOr<Eigen::Isometry3d> PoseFromProto(const v1::Pose& pose, const std::string& field);
void ToProto(const Eigen::Isometry3d& X, v1::Pose* out);

/// kInvalidArgument naming `field` when a value is not finite or min > max in some axis.
absl::StatusOr<AlignedBox> BoxFromProto(const v1::AlignedBox& box, const std::string& field);
void ToProto(const AlignedBox& box, v1::AlignedBox* out);

absl::StatusOr<BinModel> BinFromProto(const v1::BinModel& bin);
void ToProto(const BinModel& bin, v1::BinModel* out);

// --- point clouds ------------------------------------------------------------------------------

/// The checks that need no decoding (constant time): byte lengths a multiple of 12, normals as
/// long as the points or absent, at least one and at most `max_points` points, organized
/// width × height equal to the point count. kInvalidArgument naming the field.
absl::Status CheckCloudShape(const v1::PointCloud& cloud, int max_points);

/// Decodes the packed float32 payload (after CheckCloudShape) into doubles; kInvalidArgument
/// naming the first non-finite point or normal.
absl::StatusOr<PointCloud> CloudFromProto(const v1::PointCloud& cloud, int max_points);

/// Packs `cloud` as float32 (coordinates are rounded to float precision); labels are not sent.
void ToProto(const PointCloud& cloud, v1::PointCloud* out);

/// `cloud` with every coordinate and normal rounded to float32, as the server receives it.
PointCloud RoundToWirePrecision(const PointCloud& cloud);

// --- plan requests and results -----------------------------------------------------------------

ExplorerChoice FromProto(v1::Explorer explorer);
v1::Explorer ToProto(ExplorerChoice explorer);

/// Decodes every field but the cloud's points (CheckCloudShape only): the caller decodes those
/// with CloudFromProto when it is ready to plan.
absl::StatusOr<ServicePlanRequest> RequestFromProtoWithoutCloud(const v1::PlanRequest& request,
                                                                int max_cloud_points);

/// The whole request, cloud included.
absl::StatusOr<ServicePlanRequest> FromProto(const v1::PlanRequest& request, int max_cloud_points);
void ToProto(const ServicePlanRequest& request, v1::PlanRequest* out);

/// `index` = position in the plan's found order, `gripper` = the name of the grasp's gripper.
void ToProto(const GraspCandidate& grasp, int index, const std::string& gripper,
             v1::GraspCandidate* out);
/// Every field but the gripper's name (GraspCandidate::tool stays 0).
GraspCandidate FromProto(const v1::GraspCandidate& grasp);
/// With GraspCandidate::tool the position of `grasp.gripper` in `tools` (a tool set's names in
/// order; empty for a one-gripper plan, then tool is 0). kInvalidArgument naming the gripper
/// when it is not in a non-empty `tools`.
absl::StatusOr<GraspCandidate> FromProto(const v1::GraspCandidate& grasp,
                                         const std::vector<std::string>& tools);

/// The summary of `reply` (reply.result.grasps are not copied; reply.per_gripper is).
void ToProto(const PlanReply& reply, v1::PlanSummary* out);

/// A reply from a summary and the grasps in found order (streaming): result.grasps become
/// found_order ranked by summary.ranking (rank set). `tools` is per_gripper's names, or the one
/// gripper. kInvalidArgument if the ranking names a grasp that was not received.
absl::StatusOr<PlanReply> FromProto(const v1::PlanSummary& summary,
                                    const std::vector<GraspCandidate>& found_order);

/// A reply from the unary response: grasps already best first, each grasp's tool set from its
/// gripper's position in summary.per_gripper. kInvalidArgument for a grasp whose gripper is not
/// among them.
absl::StatusOr<PlanReply> FromProto(const v1::PlanResponse& response);

/// The found-order indices of `ranked` (best first) within `found_order`, matching grasps by
/// tool, seed_index and pose (one seed gives one grasp per member of its fit's family: tilted,
/// spun or slid; each tool of a tool set numbers its own seeds); -1 for a grasp not in
/// found_order.
std::vector<int> RankingByFoundOrder(const std::vector<GraspCandidate>& found_order,
                                     const std::vector<GraspCandidate>& ranked);

// --- server information ------------------------------------------------------------------------

void ToProto(const GripperInfo& info, v1::GripperInfo* out);
GripperInfo FromProto(const v1::GripperInfo& info);
void ToProto(const ModelSlotInfo& info, v1::ModelSlot* out);
ModelSlotInfo FromProto(const v1::ModelSlot& info);
void ToProto(const ServerLimits& limits, v1::ServerLimits* out);
ServerLimits FromProto(const v1::ServerLimits& limits);
void ToProto(const ServerInfo& info, v1::ServerInfo* out);
ServerInfo FromProto(const v1::ServerInfo& info);

}  // namespace fitgrasp::convert
