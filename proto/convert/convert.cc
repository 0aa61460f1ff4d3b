#include "proto/convert/convert.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace fitgrasp::convert {
namespace {

// The wire layout is little-endian float32; decoding copies the bytes as they are.
static_assert(std::endian::native == std::endian::little,
              "packed float32 clouds are decoded on little-endian hosts only");

constexpr size_t kBytesPerPoint = 3 * sizeof(float);

std::string Vec(const Eigen::Vector3d& v) {
  return absl::StrFormat("(%g, %g, %g)", v.x(), v.y(), v.z());
}

void PackFloat3(const Eigen::Matrix3Xd& m, std::string* out) {
  out->resize(static_cast<size_t>(m.cols()) * kBytesPerPoint);
  char* p = out->data();
  for (Eigen::Index i = 0; i < m.cols(); ++i) {
    const float xyz[3] = {static_cast<float>(m(0, i)), static_cast<float>(m(1, i)),
                          static_cast<float>(m(2, i))};
    std::memcpy(p + static_cast<size_t>(i) * kBytesPerPoint, xyz, kBytesPerPoint);
  }
}

// Unpacks float32 triples into `m` (3 x n); returns the index of the first non-finite triple,
// or -1.
Eigen::Index UnpackFloat3(const std::string& bytes, Eigen::Matrix3Xd* m) {
  const auto n = static_cast<Eigen::Index>(bytes.size() / kBytesPerPoint);
  m->resize(3, n);
  const char* p = bytes.data();
  Eigen::Index first_bad = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    float xyz[3];
    std::memcpy(xyz, p + static_cast<size_t>(i) * kBytesPerPoint, kBytesPerPoint);
    (*m)(0, i) = xyz[0];
    (*m)(1, i) = xyz[1];
    (*m)(2, i) = xyz[2];
    if (first_bad < 0 &&
        !(std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]))) {
      first_bad = i;
    }
  }
  return first_bad;
}

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

Eigen::Vector3d FromProto(const v1::Vector3& v) { return {v.x(), v.y(), v.z()}; }

void ToProto(const Eigen::Vector3d& v, v1::Vector3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

absl::StatusOr<Eigen::Isometry3d> PoseFromProto(const v1::Pose& pose, const std::string& field) {
  const Eigen::Vector3d p = FromProto(pose.position());
  const v1::Quaternion& q = pose.orientation();
  const Eigen::Quaterniond quat(q.w(), q.x(), q.y(), q.z());
  if (!Finite(p) || !quat.coeffs().allFinite()) {
    return absl::InvalidArgumentError(absl::StrCat(field, " is not finite"));
  }
  if (!pose.has_orientation()) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = p;
    return X;
  }
  if (std::abs(quat.norm() - 1.0) > 1e-3) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s.orientation is not a unit quaternion (norm %g)", field, quat.norm()));
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = quat.normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

void ToProto(const Eigen::Isometry3d& X, v1::Pose* out) {
  ToProto(Eigen::Vector3d(X.translation()), out->mutable_position());
  const Eigen::Quaterniond q(X.linear());
  v1::Quaternion* o = out->mutable_orientation();
  o->set_w(q.w());
  o->set_x(q.x());
  o->set_y(q.y());
  o->set_z(q.z());
}

absl::StatusOr<AlignedBox> BoxFromProto(const v1::AlignedBox& box, const std::string& field) {
  AlignedBox b{FromProto(box.min()), FromProto(box.max())};
  if (!Finite(b.min) || !Finite(b.max)) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, " is not finite: min ", Vec(b.min), ", max ", Vec(b.max)));
  }
  if (b.IsEmpty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        field, ".min must be <= max in every axis, got min ", Vec(b.min), ", max ", Vec(b.max)));
  }
  return b;
}

void ToProto(const AlignedBox& box, v1::AlignedBox* out) {
  ToProto(box.min, out->mutable_min());
  ToProto(box.max, out->mutable_max());
}

absl::StatusOr<BinModel> BinFromProto(const v1::BinModel& bin) {
  BinModel b;
  b.inner_size = {bin.inner_size_x(), bin.inner_size_y()};
  b.wall_height = bin.wall_height();
  b.wall_thickness = bin.wall_thickness();
  b.floor_thickness = bin.floor_thickness();
  if (!b.inner_size.allFinite() || !std::isfinite(b.wall_height) ||
      !std::isfinite(b.wall_thickness) || !std::isfinite(b.floor_thickness)) {
    return absl::InvalidArgumentError("bin sizes must be finite");
  }
  if (bin.has_x_cb()) {
    auto X_CB = PoseFromProto(bin.x_cb(), "bin.x_cb");
    if (!X_CB.ok()) return X_CB.status();
    b.X_CB = *X_CB;
  }
  return b;
}

void ToProto(const BinModel& bin, v1::BinModel* out) {
  out->set_inner_size_x(bin.inner_size.x());
  out->set_inner_size_y(bin.inner_size.y());
  out->set_wall_height(bin.wall_height);
  out->set_wall_thickness(bin.wall_thickness);
  out->set_floor_thickness(bin.floor_thickness);
  ToProto(bin.X_CB, out->mutable_x_cb());
}

absl::Status CheckCloudShape(const v1::PointCloud& cloud, int max_points) {
  const size_t bytes = cloud.points_xyz().size();
  if (bytes == 0) {
    return absl::InvalidArgumentError("cloud has no points (cloud.points_xyz is empty)");
  }
  if (bytes % kBytesPerPoint != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("cloud.points_xyz has ", bytes,
                     " bytes, not a multiple of 12 (3 little-endian float32 x, y, z per point)"));
  }
  const size_t n = bytes / kBytesPerPoint;
  if (n > static_cast<size_t>(std::max(0, max_points))) {
    return absl::InvalidArgumentError(absl::StrCat("cloud has ", n,
                                                   " points; this server's limit is ", max_points,
                                                   " (ServerLimits.max_cloud_points)"));
  }
  const size_t normal_bytes = cloud.normals_xyz().size();
  if (normal_bytes != 0 && normal_bytes != bytes) {
    return absl::InvalidArgumentError(absl::StrCat("cloud.normals_xyz has ", normal_bytes,
                                                   " bytes but cloud.points_xyz has ", bytes,
                                                   ": send one normal per point, or none"));
  }
  const uint64_t organized = static_cast<uint64_t>(cloud.width()) * cloud.height();
  const bool unorganized =
      (cloud.width() == 0 && cloud.height() == 0) || (cloud.height() == 1 && cloud.width() == n);
  if (!unorganized && organized != n) {
    return absl::InvalidArgumentError(absl::StrCat("cloud.width x cloud.height = ", cloud.width(),
                                                   " x ", cloud.height(), " = ", organized,
                                                   " but the cloud has ", n, " points"));
  }
  return absl::OkStatus();
}

absl::StatusOr<PointCloud> CloudFromProto(const v1::PointCloud& cloud, int max_points) {
  if (absl::Status shape = CheckCloudShape(cloud, max_points); !shape.ok()) return shape;
  PointCloud out;
  if (const Eigen::Index bad = UnpackFloat3(cloud.points_xyz(), &out.points); bad >= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("cloud point ", bad, " is not finite: ", Vec(out.points.col(bad))));
  }
  if (!cloud.normals_xyz().empty()) {
    if (const Eigen::Index bad = UnpackFloat3(cloud.normals_xyz(), &out.normals); bad >= 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("cloud normal ", bad, " is not finite: ", Vec(out.normals.col(bad))));
    }
  }
  out.width = static_cast<int>(cloud.width());
  out.height = static_cast<int>(cloud.height());
  if (out.width == 0 && out.height == 0) {
    out.width = out.size();
    out.height = 1;
  }
  if (!cloud.frame_id().empty()) out.frame_id = cloud.frame_id();
  if (cloud.has_sensor_origin()) {
    const Eigen::Vector3d origin = FromProto(cloud.sensor_origin());
    if (!Finite(origin)) {
      return absl::InvalidArgumentError(
          absl::StrCat("cloud.sensor_origin is not finite: ", Vec(origin)));
    }
    out.sensor_origin = origin;
  }
  return out;
}

void ToProto(const PointCloud& cloud, v1::PointCloud* out) {
  PackFloat3(cloud.points, out->mutable_points_xyz());
  if (cloud.has_normals()) {
    PackFloat3(cloud.normals, out->mutable_normals_xyz());
  } else {
    out->clear_normals_xyz();
  }
  const bool organized = cloud.width > 0 && cloud.height > 1 &&
                         static_cast<int64_t>(cloud.width) * cloud.height == cloud.size();
  out->set_width(organized ? static_cast<uint32_t>(cloud.width) : 0u);
  out->set_height(organized ? static_cast<uint32_t>(cloud.height) : 0u);
  out->set_frame_id(cloud.frame_id);
  if (cloud.sensor_origin) {
    ToProto(*cloud.sensor_origin, out->mutable_sensor_origin());
  } else {
    out->clear_sensor_origin();
  }
}

PointCloud RoundToWirePrecision(const PointCloud& cloud) {
  PointCloud out = cloud;
  out.points = cloud.points.cast<float>().cast<double>();
  if (cloud.has_normals()) out.normals = cloud.normals.cast<float>().cast<double>();
  out.labels.clear();
  return out;
}

ExplorerChoice FromProto(v1::Explorer explorer) {
  switch (explorer) {
    case v1::EXPLORER_BASELINE:
      return ExplorerChoice::kBaseline;
    case v1::EXPLORER_RCNN:
      return ExplorerChoice::kRcnn;
    case v1::EXPLORER_AUTO:
      return ExplorerChoice::kAuto;
    default:
      return ExplorerChoice::kServerDefault;
  }
}

v1::Explorer ToProto(ExplorerChoice explorer) {
  switch (explorer) {
    case ExplorerChoice::kBaseline:
      return v1::EXPLORER_BASELINE;
    case ExplorerChoice::kRcnn:
      return v1::EXPLORER_RCNN;
    case ExplorerChoice::kAuto:
      return v1::EXPLORER_AUTO;
    case ExplorerChoice::kServerDefault:
      break;
  }
  return v1::EXPLORER_UNSPECIFIED;
}

absl::StatusOr<ServicePlanRequest> RequestFromProtoWithoutCloud(const v1::PlanRequest& request,
                                                                int max_cloud_points) {
  ServicePlanRequest out;
  if (absl::Status shape = CheckCloudShape(request.cloud(), max_cloud_points); !shape.ok()) {
    return shape;
  }
  out.gripper = request.gripper();
  out.tool_set.assign(request.tool_set().begin(), request.tool_set().end());
  if (request.has_roi()) {
    auto roi = BoxFromProto(request.roi(), "roi");
    if (!roi.ok()) return roi.status();
    out.roi_C = *roi;
  }
  if (request.has_bin()) {
    auto bin = BinFromProto(request.bin());
    if (!bin.ok()) return bin.status();
    out.bin = *bin;
  }
  if (request.has_max_grasps()) out.max_grasps = request.max_grasps();
  if (!v1::Explorer_IsValid(request.explorer())) {
    return absl::InvalidArgumentError(
        absl::StrCat("explorer ", static_cast<int>(request.explorer()), " is not a known value"));
  }
  out.explorer = FromProto(request.explorer());
  if (request.has_seed()) out.seed = request.seed();
  const v1::PlannerOverrides& o = request.overrides();
  PlannerOverrides& r = out.overrides;
  if (o.has_max_isf_runs()) r.max_isf_runs = o.max_isf_runs();
  if (o.has_time_budget_s()) r.time_budget_s = o.time_budget_s();
  if (o.has_min_finger_coverage()) r.min_finger_coverage = o.min_finger_coverage();
  if (o.has_max_point_to_plane_rms()) r.max_point_to_plane_rms = o.max_point_to_plane_rms();
  if (o.has_reach_cone_half_angle()) r.reach_cone_half_angle = o.reach_cone_half_angle();
  if (o.has_workspace()) {
    auto box = BoxFromProto(o.workspace(), "overrides.workspace");
    if (!box.ok()) return box.status();
    r.workspace_C = *box;
  }
  if (o.has_dedup_distance()) r.dedup_distance = o.dedup_distance();
  if (o.has_dedup_angle()) r.dedup_angle = o.dedup_angle();
  if (o.has_voxel()) r.voxel = o.voxel();
  if (o.has_approach_axis()) r.approach_axis_C = FromProto(o.approach_axis());
  if (o.has_approach_distance()) r.approach_distance = o.approach_distance();
  if (o.has_batch_size()) r.batch_size = o.batch_size();
  r.by_name.insert(o.by_name().begin(), o.by_name().end());
  return out;
}

absl::StatusOr<ServicePlanRequest> FromProto(const v1::PlanRequest& request, int max_cloud_points) {
  auto out = RequestFromProtoWithoutCloud(request, max_cloud_points);
  if (!out.ok()) return out.status();
  auto cloud = CloudFromProto(request.cloud(), max_cloud_points);
  if (!cloud.ok()) return cloud.status();
  out->cloud = *std::move(cloud);
  return out;
}

void ToProto(const ServicePlanRequest& request, v1::PlanRequest* out) {
  out->set_gripper(request.gripper);
  for (const std::string& name : request.tool_set) out->add_tool_set(name);
  ToProto(request.cloud, out->mutable_cloud());
  if (request.roi_C) ToProto(*request.roi_C, out->mutable_roi());
  if (request.bin) ToProto(*request.bin, out->mutable_bin());
  if (request.max_grasps) out->set_max_grasps(*request.max_grasps);
  out->set_explorer(ToProto(request.explorer));
  if (request.seed) out->set_seed(*request.seed);
  const PlannerOverrides& r = request.overrides;
  v1::PlannerOverrides* o = out->mutable_overrides();
  if (r.max_isf_runs) o->set_max_isf_runs(*r.max_isf_runs);
  if (r.time_budget_s) o->set_time_budget_s(*r.time_budget_s);
  if (r.min_finger_coverage) o->set_min_finger_coverage(*r.min_finger_coverage);
  if (r.max_point_to_plane_rms) o->set_max_point_to_plane_rms(*r.max_point_to_plane_rms);
  if (r.reach_cone_half_angle) o->set_reach_cone_half_angle(*r.reach_cone_half_angle);
  if (r.workspace_C) ToProto(*r.workspace_C, o->mutable_workspace());
  if (r.dedup_distance) o->set_dedup_distance(*r.dedup_distance);
  if (r.dedup_angle) o->set_dedup_angle(*r.dedup_angle);
  if (r.voxel) o->set_voxel(*r.voxel);
  if (r.approach_axis_C) ToProto(*r.approach_axis_C, o->mutable_approach_axis());
  if (r.approach_distance) o->set_approach_distance(*r.approach_distance);
  if (r.batch_size) o->set_batch_size(*r.batch_size);
  for (const auto& [name, value] : r.by_name) (*o->mutable_by_name())[name] = value;
}

void ToProto(const GraspCandidate& g, int index, const std::string& gripper,
             v1::GraspCandidate* out) {
  out->set_index(index);
  out->set_gripper(gripper);
  ToProto(g.X_CG, out->mutable_x_cg());
  out->set_width(g.width);
  out->set_pregrasp_width(g.pregrasp_width);
  ToProto(g.approach_C, out->mutable_approach());
  out->set_approach_distance(g.approach_distance);
  v1::FitErrors* fit = out->mutable_fit();
  fit->set_fit_error(g.fit_error);
  fit->set_point_to_plane_rms(g.point_to_plane_rms);
  fit->set_point_rms(g.point_rms);
  fit->set_normal_error(g.normal_error);
  fit->set_coverage(g.coverage);
  fit->set_virtual_support(g.virtual_support);
  fit->set_correspondences_left(g.correspondences[0]);
  fit->set_correspondences_right(g.correspondences[1]);
  out->set_collision_free(g.collision_free);
  out->set_reachable(g.reachable);
  out->set_score(g.score);
  out->set_rank(g.rank);
  out->set_seed_index(g.seed_index);
  out->set_region(g.region);
  out->set_found_after_s(g.found_after_s);
  out->set_family_tilt(g.family_tilt);
  out->set_family_slide(g.family_slide);
  out->set_clear_approach(g.clear_approach);
}

GraspCandidate FromProto(const v1::GraspCandidate& in) {
  GraspCandidate g;
  // The server sends exact rotations; a malformed one falls back to the translation only.
  g.X_CG = PoseFromProto(in.x_cg(), "x_cg").value_or(Eigen::Isometry3d::Identity());
  g.width = in.width();
  g.pregrasp_width = in.pregrasp_width();
  g.approach_C = FromProto(in.approach());
  g.approach_distance = in.approach_distance();
  g.fit_error = in.fit().fit_error();
  g.point_to_plane_rms = in.fit().point_to_plane_rms();
  g.point_rms = in.fit().point_rms();
  g.normal_error = in.fit().normal_error();
  g.coverage = in.fit().coverage();
  g.virtual_support = in.fit().virtual_support();
  g.correspondences = {in.fit().correspondences_left(), in.fit().correspondences_right()};
  g.collision_free = in.collision_free();
  g.reachable = in.reachable();
  g.score = in.score();
  g.rank = in.rank();
  g.seed_index = in.seed_index();
  g.region = in.region();
  g.found_after_s = in.found_after_s();
  g.family_tilt = in.family_tilt();
  g.family_slide = in.family_slide();
  g.clear_approach = in.clear_approach();
  return g;
}

absl::StatusOr<GraspCandidate> FromProto(const v1::GraspCandidate& in,
                                         const std::vector<std::string>& tools) {
  GraspCandidate g = FromProto(in);
  if (tools.empty()) return g;
  const auto it = std::find(tools.begin(), tools.end(), in.gripper());
  if (it == tools.end()) {
    return absl::InvalidArgumentError(
        absl::StrCat("grasp ", in.index(), " names gripper '", in.gripper(),
                     "', which is not in the tool set [", absl::StrJoin(tools, ", "), "]"));
  }
  g.tool = static_cast<int>(it - tools.begin());
  return g;
}

void ToProto(const PlanReply& reply, v1::PlanSummary* out) {
  const PlanResult& r = reply.result;
  out->set_request_id(reply.request_id);
  out->set_grasps(static_cast<int>(r.grasps.size()));
  out->mutable_ranking()->Assign(reply.ranking.begin(), reply.ranking.end());
  out->set_stop_reason(r.stop_reason);
  out->set_explorer(r.explorer);
  out->set_gripper(reply.gripper);
  out->set_isf_runs(r.isf_runs);
  out->set_duplicates(r.duplicates);
  out->set_tilted_grasps(r.tilted_grasps);
  for (const auto& [reason, n] : r.rejections) (*out->mutable_rejections())[reason] = n;
  out->set_no_grasp_reason(r.no_grasp_reason);
  out->set_input_points(r.input_points);
  out->set_scene_points(r.scene_points);
  out->set_queue_wait_s(reply.queue_wait_s);
  out->set_prepare_s(r.prepare_ms * 1e-3);
  out->set_first_grasp_s(r.first_grasp_ms < 0 ? -1.0 : r.first_grasp_ms * 1e-3);
  out->set_plan_s(r.total_ms * 1e-3);
  for (const ToolPlanSummary& t : reply.per_gripper) {
    v1::ToolPlanSummary* o = out->add_per_gripper();
    o->set_gripper(t.gripper);
    o->set_grasps(t.grasps);
    o->set_isf_runs(t.isf_runs);
    o->set_stop_reason(t.stop_reason);
    o->set_plan_s(t.plan_s);
  }
}

namespace {

PlanReply SummaryFields(const v1::PlanSummary& s) {
  PlanReply reply;
  reply.request_id = s.request_id();
  reply.gripper = s.gripper();
  reply.ranking.assign(s.ranking().begin(), s.ranking().end());
  reply.queue_wait_s = s.queue_wait_s();
  PlanResult& r = reply.result;
  r.stop_reason = s.stop_reason();
  r.explorer = s.explorer();
  r.isf_runs = s.isf_runs();
  r.duplicates = s.duplicates();
  r.tilted_grasps = s.tilted_grasps();
  for (const auto& [reason, n] : s.rejections()) r.rejections[reason] = n;
  r.no_grasp_reason = s.no_grasp_reason();
  r.input_points = s.input_points();
  r.scene_points = s.scene_points();
  r.prepare_ms = s.prepare_s() * 1e3;
  r.first_grasp_ms = s.first_grasp_s() < 0 ? -1.0 : s.first_grasp_s() * 1e3;
  r.total_ms = s.plan_s() * 1e3;
  for (const v1::ToolPlanSummary& t : s.per_gripper()) {
    reply.per_gripper.push_back({.gripper = t.gripper(),
                                 .grasps = t.grasps(),
                                 .isf_runs = t.isf_runs(),
                                 .stop_reason = t.stop_reason(),
                                 .plan_s = t.plan_s()});
    reply.tools.push_back(t.gripper());
  }
  if (reply.tools.empty()) reply.tools = {s.gripper()};
  return reply;
}

}  // namespace

absl::StatusOr<PlanReply> FromProto(const v1::PlanSummary& summary,
                                    const std::vector<GraspCandidate>& found_order) {
  PlanReply reply = SummaryFields(summary);
  reply.result.grasps.reserve(reply.ranking.size());
  for (const int index : reply.ranking) {
    if (index < 0 || static_cast<size_t>(index) >= found_order.size()) {
      return absl::InvalidArgumentError(absl::StrCat("summary ranking names grasp ", index, " but ",
                                                     found_order.size(), " were received"));
    }
    GraspCandidate g = found_order[static_cast<size_t>(index)];
    g.rank = static_cast<int>(reply.result.grasps.size());
    reply.result.grasps.push_back(g);
  }
  return reply;
}

absl::StatusOr<PlanReply> FromProto(const v1::PlanResponse& response) {
  PlanReply reply = SummaryFields(response.summary());
  const std::vector<std::string> tool_set =
      response.summary().per_gripper().empty() ? std::vector<std::string>() : reply.tools;
  for (const v1::GraspCandidate& g : response.grasps()) {
    absl::StatusOr<GraspCandidate> grasp = FromProto(g, tool_set);
    if (!grasp.ok()) return grasp.status();
    reply.result.grasps.push_back(*std::move(grasp));
  }
  return reply;
}

std::vector<int> RankingByFoundOrder(const std::vector<GraspCandidate>& found_order,
                                     const std::vector<GraspCandidate>& ranked) {
  std::vector<int> ranking;
  ranking.reserve(ranked.size());
  for (const GraspCandidate& g : ranked) {
    int index = -1;
    for (size_t i = 0; i < found_order.size(); ++i) {
      // The same grasp, copied: family members of one seed differ in pose (tilted, spun, slid).
      if (found_order[i].tool == g.tool && found_order[i].seed_index == g.seed_index &&
          found_order[i].family_tilt == g.family_tilt &&
          found_order[i].family_slide == g.family_slide &&
          found_order[i].X_CG.matrix() == g.X_CG.matrix()) {
        index = static_cast<int>(i);
        break;
      }
    }
    ranking.push_back(index);
  }
  return ranking;
}

void ToProto(const GripperInfo& info, v1::GripperInfo* out) {
  out->set_name(info.name);
  out->set_description(info.description);
  out->set_min_width(info.min_width);
  out->set_max_width(info.max_width);
  out->set_initial_width(info.initial_width);
  out->set_source(info.source);
  out->set_sha256(info.sha256);
  out->set_is_default(info.is_default);
}

GripperInfo FromProto(const v1::GripperInfo& info) {
  return {.name = info.name(),
          .description = info.description(),
          .min_width = info.min_width(),
          .max_width = info.max_width(),
          .initial_width = info.initial_width(),
          .source = info.source(),
          .sha256 = info.sha256(),
          .is_default = info.is_default()};
}

void ToProto(const ModelSlotInfo& info, v1::ModelSlot* out) {
  out->set_kind(info.kind);
  out->set_loaded(info.loaded);
  out->set_name(info.name);
  out->set_path(info.path);
  out->set_sha256(info.sha256);
  out->set_status(info.status);
}

ModelSlotInfo FromProto(const v1::ModelSlot& info) {
  return {.kind = info.kind(),
          .loaded = info.loaded(),
          .name = info.name(),
          .path = info.path(),
          .sha256 = info.sha256(),
          .status = info.status()};
}

void ToProto(const ServerLimits& l, v1::ServerLimits* out) {
  out->set_max_cloud_points(l.max_cloud_points);
  out->set_max_receive_message_bytes(l.max_receive_message_bytes);
  out->set_max_grasps(l.max_grasps);
  out->set_max_isf_runs(l.max_isf_runs);
  out->set_max_time_budget_s(l.max_time_budget_s);
  out->set_max_registered_grippers(l.max_registered_grippers);
  out->set_concurrent_plans(l.concurrent_plans);
  out->set_queue_depth(l.queue_depth);
  out->set_isf_threads(l.isf_threads);
  out->set_max_tool_set(l.max_tool_set);
}

ServerLimits FromProto(const v1::ServerLimits& l) {
  return {.max_cloud_points = l.max_cloud_points(),
          .max_receive_message_bytes = l.max_receive_message_bytes(),
          .max_grasps = l.max_grasps(),
          .max_isf_runs = l.max_isf_runs(),
          .max_time_budget_s = l.max_time_budget_s(),
          .max_registered_grippers = l.max_registered_grippers(),
          .concurrent_plans = l.concurrent_plans(),
          .queue_depth = l.queue_depth(),
          .isf_threads = l.isf_threads(),
          .max_tool_set = l.max_tool_set()};
}

void ToProto(const ServerInfo& info, v1::ServerInfo* out) {
  out->set_server_version(info.server_version);
  out->set_api_version(info.api_version);
  out->set_grpc_version(info.grpc_version);
  out->set_protobuf_version(info.protobuf_version);
  ToProto(info.limits, out->mutable_limits());
  for (const GripperInfo& g : info.grippers) ToProto(g, out->add_grippers());
  for (const ModelSlotInfo& m : info.models) ToProto(m, out->add_models());
  for (const std::string& e : info.explorers) out->add_explorers(e);
  out->set_default_gripper(info.default_gripper);
  for (const PlannerOverrideInfo& option : info.planner_options) {
    v1::PlannerOptionInfo* o = out->add_planner_options();
    o->set_name(option.name);
    o->set_description(option.description);
  }
}

ServerInfo FromProto(const v1::ServerInfo& info) {
  ServerInfo out;
  out.server_version = info.server_version();
  out.api_version = info.api_version();
  out.grpc_version = info.grpc_version();
  out.protobuf_version = info.protobuf_version();
  out.limits = FromProto(info.limits());
  for (const v1::GripperInfo& g : info.grippers()) out.grippers.push_back(FromProto(g));
  for (const v1::ModelSlot& m : info.models()) out.models.push_back(FromProto(m));
  out.explorers.assign(info.explorers().begin(), info.explorers().end());
  out.default_gripper = info.default_gripper();
  for (const v1::PlannerOptionInfo& o : info.planner_options()) {
    out.planner_options.push_back({o.name(), o.description()});
  }
  return out;
}

}  // namespace fitgrasp::convert
