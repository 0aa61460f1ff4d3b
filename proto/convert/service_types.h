#pragma once

// Plain C++ value types of the grasp service API (fitgrasp.v1), shared by the server and the
// client; proto/convert/convert.h maps them to and from the messages. Units and frames as in
// proto/fitgrasp/v1/types.proto: SI, cloud frame C, gripper frame G.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"
#include "core/planning/bin_model.h"
#include "core/planning/grasp_candidate.h"
#include "core/planning/grasp_planner.h"
#include "core/planning/planner_overrides.h"
#include "core/planning/tool_set_planner.h"

namespace fitgrasp {

/// Which explorer proposes the ISF seeds (fitgrasp.v1.Explorer).
enum class ExplorerChoice {
  kServerDefault,  ///< The server's configured default.
  kBaseline,       ///< k-means centres + guided sampling.
  kRcnn,           ///< The learned detector; the server needs one loaded.
  kAuto,           ///< kRcnn when a detector is loaded, else kBaseline.
};

/// "default", "baseline", "rcnn" or "auto".
std::string_view ExplorerChoiceName(ExplorerChoice choice);

/// Parses ExplorerChoiceName's spellings; nullopt for anything else.
std::optional<ExplorerChoice> ParseExplorerChoice(std::string_view name);

/// Planner settings one request changes; unset fields keep the server's values. Same units and
/// meaning as the PlannerOptions fields of the same names.
struct PlannerOverrides {
  std::optional<int> max_isf_runs = std::nullopt;
  std::optional<double> time_budget_s = std::nullopt;
  std::optional<double> min_finger_coverage = std::nullopt;
  std::optional<double> max_point_to_plane_rms = std::nullopt;  ///< Metres.
  std::optional<double> reach_cone_half_angle = std::nullopt;   ///< Radians.
  std::optional<AlignedBox> workspace_C = std::nullopt;
  std::optional<double> dedup_distance = std::nullopt;  ///< Metres.
  std::optional<double> dedup_angle = std::nullopt;     ///< Radians.
  std::optional<double> voxel = std::nullopt;           ///< scene.voxel, metres.
  std::optional<Eigen::Vector3d> approach_axis_C =
      std::nullopt;                                        ///< explorer.pose.approach_axis_C.
  std::optional<double> approach_distance = std::nullopt;  ///< collision.approach_distance, metres.
  std::optional<int> batch_size = std::nullopt;
  /// Any option of ListPlannerOverrides() by name, applied after the fields above.
  std::map<std::string, double> by_name = {};
};

/// `base` with `max_grasps` (when set), every set field of `overrides`, then `by_name`
/// (ApplyPlannerOverride) written over it. kInvalidArgument for an unknown name or a value out of
/// its range; the result is not validated as a whole: call Validate(const PlannerOptions&).
absl::StatusOr<PlannerOptions> ApplyOverrides(PlannerOptions base,
                                              const PlannerOverrides& overrides,
                                              std::optional<int> max_grasps = std::nullopt);

/// One plan request to the service (fitgrasp.v1.PlanRequest).
struct ServicePlanRequest {
  /// Gripper name; empty = the server's default gripper (or, with `tool_set`, none).
  std::string gripper = {};
  /// A tool set: when not empty, the server plans with each of these grippers in turn and ranks
  /// all their grasps in one list (`gripper` must be empty); GraspCandidate::tool is the position
  /// of a grasp's gripper here. At most ServerLimits::max_tool_set names, each once.
  std::vector<std::string> tool_set = {};
  PointCloud cloud = {};  ///< Frame C, metres (sent as float32).
  std::optional<AlignedBox> roi_C = std::nullopt;
  std::optional<BinModel> bin = std::nullopt;
  std::optional<int> max_grasps = std::nullopt;
  ExplorerChoice explorer = ExplorerChoice::kServerDefault;
  std::optional<uint64_t> seed = std::nullopt;
  PlannerOverrides overrides = {};
};

/// One gripper's plan within a tool set (fitgrasp.v1.ToolPlanSummary).
struct ToolPlanSummary {
  std::string gripper = {};
  int grasps = 0;  ///< Accepted by this gripper, kept in the merged list or not.
  int isf_runs = 0;
  std::string stop_reason = {};  ///< As PlanResult::stop_reason.
  double plan_s = 0.0;           ///< This gripper's own planning time, seconds.
};

/// A finished plan as the service reports it (fitgrasp.v1.PlanSummary + the grasps).
struct PlanReply {
  std::string request_id = {};
  std::string gripper = {};  ///< The gripper planned with; a tool set's names joined by ",".
  /// The grippers in tool order: GraspCandidate::tool of result.grasps indexes it (one name for
  /// a one-gripper plan).
  std::vector<std::string> tools = {};
  std::vector<ToolPlanSummary> per_gripper = {};  ///< A tool set's plans, in tool order.
  /// grasps best first (rank set); timings in ms from the server receiving the request.
  PlanResult result = {};
  /// result.grasps[i] is the grasp found ranking[i]-th (0-based): found-order indices best first.
  std::vector<int> ranking = {};
  double queue_wait_s = 0.0;  ///< From arrival to the start of planning.
};

/// A tool set's plan as one reply: `set.grasps` as result.grasps (best first, rank set), the
/// tools' counts added (ISF runs, rejections, duplicates, skipped seeds), prepare_ms the shared
/// thinning plus each tool's own preparation, scene_points the most any tool kept, and one
/// ToolPlanSummary per tool that planned. `grippers` names the tools in order (GraspCandidate::
/// tool indexes it); PlanReply::gripper is their names joined by ",". request_id, ranking and
/// queue_wait_s are left for the caller.
PlanReply ToolSetReply(const ToolSetPlanResult& set, const std::vector<std::string>& grippers);

/// A gripper the server can plan with (fitgrasp.v1.GripperInfo).
struct GripperInfo {
  std::string name = {};
  std::string description = {};
  double min_width = 0.0;  ///< Metres.
  double max_width = 0.0;
  double initial_width = 0.0;
  std::string source = {};  ///< "file:<path>" or "rpc".
  std::string sha256 = {};  ///< Lower-case hex of the YAML text and the mesh bytes.
  bool is_default = false;
};

/// A learned-model slot of the server (fitgrasp.v1.ModelSlot).
struct ModelSlotInfo {
  std::string kind = {};  ///< "detector".
  bool loaded = false;
  std::string name = {};
  std::string path = {};
  std::string sha256 = {};
  std::string status = {};  ///< In words.
};

/// What a server accepts (fitgrasp.v1.ServerLimits).
struct ServerLimits {
  int max_cloud_points = 0;
  int64_t max_receive_message_bytes = 0;
  int max_grasps = 0;
  int max_isf_runs = 0;
  double max_time_budget_s = 0.0;
  int max_registered_grippers = 0;
  int concurrent_plans = 0;
  int queue_depth = 0;
  int isf_threads = 0;
  int max_tool_set = 0;  ///< Most grippers in ServicePlanRequest::tool_set.
};

/// fitgrasp.v1.ServerInfo.
struct ServerInfo {
  std::string server_version = {};
  std::string api_version = {};
  std::string grpc_version = {};
  std::string protobuf_version = {};
  ServerLimits limits = {};
  std::vector<GripperInfo> grippers = {};  ///< Sorted by name.
  std::vector<ModelSlotInfo> models = {};
  std::vector<std::string> explorers = {};
  std::string default_gripper = {};
  std::vector<PlannerOverrideInfo> planner_options = {};  ///< What by_name accepts.
};

}  // namespace fitgrasp
