// fitgrasp: the command-line front end.
//
//   fitgrasp plan --cloud FILE.{pcd,ply} [--gripper FILE.yaml[,...]] [--explorer baseline]
//                 [--max-grasps N] [--roi xmin,ymin,zmin,xmax,ymax,zmax] [--seed S] [--json]
//   fitgrasp fit  [--mesh FILE | --cloud FILE] [--gripper FILE] [--seeds N] [--seed S] [--json]
//
// `plan` runs baseline-ISF on a scene cloud and prints the collision-free grasps best first
// (DESIGN.md §5); with several grippers (a tool set) it plans with each and ranks their grasps
// in one list, each naming its gripper. `fit` runs ISF of a gripper on one object from N seeds
// and prints every fit.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "client/grasp_client.h"
#include "core/common/data_path.h"
#include "core/common/thread_pool.h"
#include "core/fitting/isf.h"
#include "core/geometry/cloud_io.h"
#include "core/geometry/cloud_validation.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_sampling.h"
#include "core/geometry/normal_estimation.h"
#include "core/gripper/gripper_yaml.h"
#include "core/planning/grasp_planner.h"
#include "core/planning/pad_alignment.h"
#include "core/planning/planner_overrides.h"
#include "core/planning/tool_set_planner.h"
#include "core/render/grasp_render.h"
#include "core/sim/scene_description.h"

namespace fitgrasp {
namespace {

struct FitArgs {
  std::string mesh;
  std::string cloud;
  std::string gripper;
  double unit_scale = 1.0;
  double spacing = 0.0005;
  int seeds = 8;
  uint64_t seed = 1;
  bool json = false;
};

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "fitgrasp: error: %s\n", std::string(status.message()).c_str());
  return status.code() == absl::StatusCode::kInvalidArgument ||
                 status.code() == absl::StatusCode::kNotFound
             ? 2
             : 1;
}

absl::StatusOr<PointCloud> LoadObject(const FitArgs& args) {
  if (!args.cloud.empty()) {
    auto cloud = LoadPointCloud(args.cloud, {.unit_scale = args.unit_scale});
    if (!cloud.ok()) return cloud.status();
    if (absl::Status valid = ValidateSceneCloud(*cloud); !valid.ok()) return valid;
    if (!cloud->has_normals()) {
      auto normals = EstimateNormals(*cloud, {.threads = 2});
      if (!normals.ok()) return normals.status();
      cloud->normals = *std::move(normals);
    }
    return cloud;
  }
  auto mesh = LoadMesh(args.mesh, args.unit_scale);
  if (!mesh.ok()) return mesh.status();
  return SampleMeshSurface(*mesh, {.spacing = args.spacing, .seed = args.seed});
}

// A start pose at surface point i: approach against its normal, random roll, origin pushed
// `depth` into the part so the fingers straddle it.
Eigen::Isometry3d SeedPose(const PointCloud& object, int i, double depth, std::mt19937_64& rng) {
  const Eigen::Vector3d n = object.normals.col(i);
  const Eigen::Vector3d z = -n;
  const Eigen::Vector3d helper =
      std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Vector3d y = z.cross(helper).normalized();
  const double roll = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
  y = Eigen::AngleAxisd(roll, z) * y;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = object.points.col(i) + depth * z;
  return X;
}

int RunFit(const FitArgs& args) {
  auto gripper = LoadGripperByNameOrPath(args.gripper);
  if (!gripper.ok()) return Fail(gripper.status());
  auto object = LoadObject(args);
  if (!object.ok()) return Fail(object.status());
  const auto t0 = std::chrono::steady_clock::now();
  auto scene = ScenePyramid::Build(*object);
  if (!scene.ok()) return Fail(scene.status());
  const double index_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "fitgrasp: gripper '%s', object %d points (%s), %d seeds\n",
               gripper->name().c_str(), object->size(),
               (args.cloud.empty() ? args.mesh : args.cloud).c_str(), args.seeds);

  std::mt19937_64 rng(args.seed);
  std::uniform_int_distribution<int> pick(0, object->size() - 1);
  if (!args.json) {
    std::printf("%-4s %-26s %8s %10s %9s %8s %6s %8s\n", "seed", "outcome", "width_mm",
                "plane_rms_mm", "coverage", "normal", "iters", "time_ms");
  }
  int ok = 0;
  for (int s = 0; s < args.seeds; ++s) {
    const Eigen::Isometry3d start =
        SeedPose(*object, pick(rng), 0.5 * gripper->initial_width(), rng);
    const auto t = std::chrono::steady_clock::now();
    auto fit = RunIsf(*gripper, *scene, start, gripper->initial_width());
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    if (!fit.ok()) return Fail(fit.status());
    ok += fit->ok() ? 1 : 0;
    const Eigen::Quaterniond q(fit->X_CG.linear());
    const Eigen::Vector3d p = fit->X_CG.translation();
    if (args.json) {
      nlohmann::json j = {{"seed", s},
                          {"outcome", IsfOutcomeName(fit->outcome)},
                          {"position", {p.x(), p.y(), p.z()}},
                          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
                          {"width", fit->width},
                          {"width_at_limit", fit->width_at_limit},
                          {"fit_error", fit->fit_error},
                          {"point_to_plane_rms", fit->point_to_plane_rms},
                          {"normal_error", fit->normal_error},
                          {"coverage", fit->coverage},
                          {"iterations", fit->total_iterations},
                          {"time_ms", ms}};
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("%-4d %-26s %8.2f %10.3f %9.2f %8.4f %6d %8.2f\n", s,
                  fit->width_at_limit && fit->ok()
                      ? absl::StrCat(IsfOutcomeName(fit->outcome), " (at width limit)").c_str()
                      : std::string(IsfOutcomeName(fit->outcome)).c_str(),
                  fit->width * 1e3, fit->point_to_plane_rms * 1e3, fit->coverage, fit->normal_error,
                  fit->total_iterations, ms);
    }
  }
  if (args.json) {
    std::printf(
        "%s\n",
        nlohmann::json(
            {{"summary", {{"seeds", args.seeds}, {"fitted", ok}, {"scene_index_ms", index_ms}}}})
            .dump()
            .c_str());
  } else {
    std::printf("%d of %d seeds fitted; scene indexed in %.1f ms\n", ok, args.seeds, index_ms);
  }
  return 0;
}

struct PlanArgs {
  std::string scene;
  std::string cloud;
  std::vector<std::string> grippers;  // One, or a tool set planned together.
  std::string explorer = "baseline";
  std::string roi;
  std::string bin;
  double unit_scale = 1.0;
  int max_grasps = 10;
  int max_isf_runs = 200;
  double time_budget_s = 2.0;
  int threads = 0;
  uint64_t seed = 1;
  std::vector<std::string> overrides;
  std::string render;
  std::string trace;  // JSON Lines file: one object per ISF run (start, fit, verdict).
  bool json = false;
  bool quiet = false;
  std::string server;  // HOST:PORT of a fitgrasp-server to plan on instead of in-process.
};

// "a,b,c,d,e,f" -> six numbers, or an error naming the text.
absl::StatusOr<std::vector<double>> ParseNumbers(const std::string& text, size_t count,
                                                 const std::string& what) {
  std::vector<double> values;
  for (const absl::string_view part : absl::StrSplit(text, ',')) {
    double v = 0.0;
    if (!absl::SimpleAtod(part, &v) || !std::isfinite(v)) {
      return absl::InvalidArgumentError(absl::StrCat(what, ": '", part, "' is not a number"));
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, " needs ", count, " comma-separated numbers, got '", text, "'"));
  }
  return values;
}

nlohmann::json GraspJson(const GraspCandidate& g, const std::string& gripper) {
  const Eigen::Quaterniond q(g.X_CG.linear());
  const Eigen::Vector3d p = g.X_CG.translation();
  return {{"rank", g.rank},
          {"gripper", gripper},
          {"position", {p.x(), p.y(), p.z()}},
          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"width", g.width},
          {"pregrasp_width", g.pregrasp_width},
          {"approach", {g.approach_C.x(), g.approach_C.y(), g.approach_C.z()}},
          {"fit_error", g.fit_error},
          {"point_to_plane_rms", g.point_to_plane_rms},
          {"normal_error", g.normal_error},
          {"coverage", g.coverage},
          {"virtual_support", g.virtual_support},
          {"collision_free", g.collision_free},
          {"reachable", g.reachable},
          {"clear_approach", g.clear_approach},
          {"score", g.score},
          {"seed_index", g.seed_index},
          {"family_tilt", g.family_tilt},
          {"family_slide", g.family_slide},
          {"found_after_ms", g.found_after_s * 1e3}};
}

// One ISF run for `plan --trace`: where it started, what it fitted and what became of it.
nlohmann::json SeedOutcomeJson(const SeedOutcome& o, const std::string& gripper) {
  const Eigen::Quaterniond q0(o.seed.X_CG.linear());
  const Eigen::Vector3d p0 = o.seed.X_CG.translation();
  nlohmann::json j = {{"gripper", gripper},
                      {"seed_index", o.seed.index},
                      {"region", o.seed.region},
                      {"start",
                       {{"position", {p0.x(), p0.y(), p0.z()}},
                        {"quaternion_wxyz", {q0.w(), q0.x(), q0.y(), q0.z()}},
                        {"width", o.seed.width}}},
                      {"verdict", o.verdict},
                      {"family_accepted", o.family_accepted}};
  if (!o.detail.empty()) j["detail"] = o.detail;
  if (o.fitted) {
    const GraspCandidate& g = o.fit;
    const Eigen::Quaterniond q(g.X_CG.linear());
    const Eigen::Vector3d p = g.X_CG.translation();
    j["fit"] = {{"position", {p.x(), p.y(), p.z()}},
                {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
                {"width", g.width},
                {"point_to_plane_rms", g.point_to_plane_rms},
                {"normal_error", g.normal_error},
                {"coverage", g.coverage},
                {"correspondences", {g.correspondences[0], g.correspondences[1]}}};
  }
  return j;
}

// `plan --server`: the same request on a running fitgrasp-server, with the gripper of the same
// name (several: the server's tool set of those names, GraspCandidate::tool their position),
// streamed through the client library; the grasps come back ranked best first.
absl::StatusOr<PlanReply> PlanOnServer(const PlanArgs& args,
                                       const std::vector<std::string>& grippers,
                                       const PlanRequest& request, const GraspCallback& on_grasp) {
  auto client = client::GraspClient::Create({.target = args.server});
  if (!client.ok()) return client.status();
  ServicePlanRequest remote{
      .gripper = grippers.size() == 1 ? grippers.front() : std::string(),
      .tool_set = grippers.size() == 1 ? std::vector<std::string>() : grippers,
      .cloud = request.cloud,
      .roi_C = request.roi_C,
      .bin = request.bin,
      .max_grasps = request.options.max_grasps,
      .explorer = ExplorerChoice::kBaseline,
      .seed = request.seed};
  remote.overrides.max_isf_runs = request.options.max_isf_runs;
  remote.overrides.time_budget_s = request.options.time_budget_s;
  for (const std::string& assignment : args.overrides) {  // Checked in-process already.
    const size_t eq = assignment.find('=');
    double value = 0.0;
    if (eq == std::string::npos || !absl::SimpleAtod(assignment.substr(eq + 1), &value)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--set needs name=number, got '", assignment, "'"));
    }
    remote.overrides.by_name[assignment.substr(0, eq)] = value;
  }
  if (!args.quiet) std::fprintf(stderr, "fitgrasp: planning on server %s\n", args.server.c_str());
  // Each gripper of a tool set plans with its own time budget, one after another.
  const double timeout_s =
      static_cast<double>(grippers.size()) * request.options.time_budget_s + 60.0;
  return (*client)->PlanGrasps(remote, on_grasp, {.timeout_s = timeout_s});
}

// The planner options for `gripper`: its YAML's planner defaults, then the command line's.
absl::StatusOr<PlannerOptions> OptionsFor(const GripperModel& gripper, const PlanArgs& args) {
  PlannerOptions options;
  if (absl::Status s = ApplyGripperPlannerDefaults(gripper.spec(), &options); !s.ok()) return s;
  options.max_grasps = args.max_grasps;
  options.max_isf_runs = args.max_isf_runs;
  options.time_budget_s = args.time_budget_s;
  bool align_pads_asked = false;
  for (const std::string& assignment : args.overrides) {
    if (absl::Status s = ApplyPlannerOverride(assignment, &options); !s.ok()) return s;
    align_pads_asked = align_pads_asked || assignment.rfind("align_pads=", 0) == 0;
  }
  // A tool set's --set reaches every gripper; say which ones the pad alignment cannot serve
  // rather than skip them unseen (the planner leaves curved fingertips as they are).
  if (align_pads_asked && options.align_pads && !HasFlatPads(gripper)) {
    std::fprintf(stderr,
                 "fitgrasp: note: gripper '%s' has curved contact faces; align_pads leaves its "
                 "fits as they are\n",
                 gripper.name().c_str());
  }
  return options;
}

// With neither a bin model nor a region of interest the seeds come from the whole cloud: on a
// room-sized scan (the PCL stereo mug: 0.69-2.59 m deep) they started on the background up to
// 2.15 m from the camera, and no gripper found the mug. Say so, with the cloud's extent, when
// the cloud spans more than half a metre.
void NoteAnUnboundedRegion(const PlanRequest& request) {
  if (request.bin || request.roi_C || request.cloud.size() == 0) return;
  const Eigen::Vector3d lo = request.cloud.points.rowwise().minCoeff();
  const Eigen::Vector3d hi = request.cloud.points.rowwise().maxCoeff();
  if ((hi - lo).maxCoeff() <= 0.5) return;
  std::fprintf(stderr,
               "fitgrasp: note: no bin model and no --roi: seeds are drawn from the whole cloud, "
               "x %.2f..%.2f, y %.2f..%.2f, z %.2f..%.2f m; pass --roi "
               "xmin,ymin,zmin,xmax,ymax,zmax to plan on the parts\n",
               lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
}

int RunPlan(const PlanArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<GripperModel> grippers;
  std::vector<GripperCollisionVolume> volumes;
  for (const std::string& name : args.grippers) {
    auto gripper = LoadGripperByNameOrPath(name);
    if (!gripper.ok()) return Fail(gripper.status());
    for (const GripperModel& other : grippers) {
      if (other.name() == gripper->name()) {
        return Fail(absl::InvalidArgumentError(absl::StrCat(
            "--gripper '", name, "': a gripper named '", other.name(), "' is already in the set")));
      }
    }
    grippers.push_back(*std::move(gripper));
  }
  if (grippers.empty()) return Fail(absl::InvalidArgumentError("--gripper names no gripper"));
  for (const GripperModel& gripper : grippers) {  // Built where the models now stay.
    auto volume = GripperCollisionVolume::Create(gripper);
    if (!volume.ok()) return Fail(volume.status());
    volumes.push_back(*std::move(volume));
  }
  const bool tool_set = grippers.size() > 1;
  std::vector<const GripperModel*> models;
  for (const GripperModel& g : grippers) models.push_back(&g);
  const GripperModel* gripper = models.front();
  if (args.explorer != "baseline") {
    return Fail(absl::InvalidArgumentError(
        absl::StrCat("unknown explorer '", args.explorer, "' (this build has: baseline)")));
  }
  PlanRequest request;
  std::string cloud_path = args.cloud;
  std::optional<PinholeView> view;
  if (!args.scene.empty()) {
    // A simulator scene folder: its fused cloud, and its bin as an obstacle and seed region.
    auto scene = LoadSceneDescription((std::filesystem::path(args.scene) / "scene.json").string());
    if (!scene.ok()) return Fail(scene.status());
    const CameraDescription* camera = scene->CloudCamera();
    if (camera == nullptr) {
      return Fail(absl::InvalidArgumentError("scene has no camera named " + scene->cloud_frame));
    }
    if (cloud_path.empty())
      cloud_path = (std::filesystem::path(args.scene) / scene->cloud).string();
    BinModel bin;
    bin.inner_size = scene->bin.inner_size;
    bin.wall_height = scene->bin.wall_height;
    bin.wall_thickness = scene->bin.wall_thickness;
    bin.floor_thickness = scene->bin.floor_thickness;
    bin.X_CB = camera->X_WC.inverse() * scene->bin.X_WB;
    request.bin = bin;
  }
  auto cloud = LoadPointCloud(cloud_path, {.unit_scale = args.unit_scale});
  if (!cloud.ok()) return Fail(cloud.status());
  request.cloud = *std::move(cloud);
  request.seed = args.seed;
  request.record_seeds = !args.trace.empty();
  if (request.record_seeds && !std::ofstream(args.trace)) {  // Refuse before planning.
    return Fail(
        absl::InvalidArgumentError(absl::StrCat("cannot write --trace file '", args.trace, "'")));
  }
  if (request.record_seeds && !args.server.empty()) {
    return Fail(
        absl::InvalidArgumentError("--trace plans in-process; it cannot be used with --server"));
  }
  // Each gripper file's planner defaults first: the command line wins over them.
  std::vector<Tool> tools;
  for (size_t t = 0; t < grippers.size(); ++t) {
    auto options = OptionsFor(grippers[t], args);
    if (!options.ok()) return Fail(options.status());
    tools.push_back({.gripper = &grippers[t], .collision = &volumes[t], .options = *options});
  }
  request.options = tools.front().options;
  if (!args.roi.empty()) {
    auto v = ParseNumbers(args.roi, 6, "--roi");
    if (!v.ok()) return Fail(v.status());
    request.roi_C = AlignedBox{{(*v)[0], (*v)[1], (*v)[2]}, {(*v)[3], (*v)[4], (*v)[5]}};
  }
  NoteAnUnboundedRegion(request);
  const int threads = args.threads > 0
                          ? args.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  ThreadPool pool(threads);
  const GraspPlanner planner(&pool);
  std::vector<std::string> gripper_names;
  for (const GripperModel& g : grippers) gripper_names.push_back(g.name());
  const std::string names = absl::StrJoin(gripper_names, ", ");
  if (!args.quiet) {
    std::fprintf(stderr, "fitgrasp: planning on %s (%d points%s) with %s '%s', %d threads\n",
                 cloud_path.c_str(), request.cloud.size(), request.bin ? ", bin model" : "",
                 tool_set ? "the tool set" : "gripper", names.c_str(), threads);
  }
  int streamed = 0;
  const GraspCallback on_grasp = [&](const GraspCandidate& g) {
    ++streamed;
    if (!args.quiet) {
      std::fprintf(stderr,
                   "fitgrasp: grasp %d found after %.1f ms (%s%swidth %.1f mm, fit %.3f mm)\n",
                   streamed, g.found_after_s * 1e3, tool_set ? models[g.tool]->name().c_str() : "",
                   tool_set ? ", " : "", g.width * 1e3, g.point_to_plane_rms * 1e3);
    }
  };
  absl::StatusOr<PlanResult> result;
  std::optional<ToolSetPlanResult> set;      // An in-process tool set's plans, for --trace.
  std::vector<ToolPlanSummary> per_gripper;  // A tool set's plans, in the tools' order.
  if (!args.server.empty()) {
    auto reply = PlanOnServer(args, gripper_names, request, on_grasp);
    if (!reply.ok()) return Fail(reply.status());
    result = std::move(reply->result);
    per_gripper = std::move(reply->per_gripper);
  } else if (tool_set) {
    auto planned = PlanWithToolSet(planner, tools, request, on_grasp);
    if (!planned.ok()) return Fail(planned.status());
    set = *std::move(planned);
    PlanReply merged = ToolSetReply(*set, gripper_names);
    result = std::move(merged.result);
    per_gripper = std::move(merged.per_gripper);
  } else {
    result = planner.Plan(*gripper, volumes.front(), request, on_grasp);
  }
  if (!result.ok()) return Fail(result.status());
  if (!args.trace.empty()) {
    std::ofstream trace(args.trace);
    std::vector<const PlanResult*> plans;  // Each tool's own runs, in the tools' order.
    if (set) {
      for (const PlanResult& p : set->per_tool) plans.push_back(&p);
    } else {
      plans.push_back(&*result);
    }
    for (size_t t = 0; t < plans.size(); ++t) {
      for (const SeedOutcome& o : plans[t]->seed_outcomes) {
        trace << SeedOutcomeJson(o, models[t]->name()).dump() << '\n';
      }
    }
    if (!trace) {
      return Fail(
          absl::UnavailableError(absl::StrCat("cannot write --trace file '", args.trace, "'")));
    }
    if (!args.quiet) std::fprintf(stderr, "fitgrasp: wrote %s\n", args.trace.c_str());
  }
  if (!args.render.empty()) {
    const std::string title =
        absl::StrCat(result->grasps.size(), " grasps, ", result->isf_runs, " ISF runs, ",
                     static_cast<int>(result->total_ms), " ms");
    if (absl::Status s =
            RenderGrasps(request.cloud, models, result->grasps,
                         view.value_or(FitView(request.cloud)), args.render, {.title = title});
        !s.ok()) {
      return Fail(s);
    }
    if (!args.quiet) std::fprintf(stderr, "fitgrasp: wrote %s\n", args.render.c_str());
  }
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (args.json) {
    for (const GraspCandidate& g : result->grasps) {
      std::printf("%s\n", GraspJson(g, models[static_cast<size_t>(g.tool)]->name()).dump().c_str());
    }
    nlohmann::json rejections = nlohmann::json::object();
    for (const auto& [reason, n] : result->rejections) rejections[reason] = n;
    nlohmann::json summary = {{"summary",
                               {{"grasps", result->grasps.size()},
                                {"explorer", result->explorer},
                                {"isf_runs", result->isf_runs},
                                {"short_list_runs", result->short_list_runs},
                                {"duplicates", result->duplicates},
                                {"skipped_seeds", result->skipped_seeds},
                                {"tilted_grasps", result->tilted_grasps},
                                {"rejections", rejections},
                                {"stop_reason", result->stop_reason},
                                {"no_grasp_reason", result->no_grasp_reason},
                                {"input_points", result->input_points},
                                {"scene_points", result->scene_points},
                                {"prepare_ms", result->prepare_ms},
                                {"first_grasp_ms", result->first_grasp_ms},
                                {"plan_ms", result->total_ms},
                                {"total_ms", total_ms}}}};
    if (tool_set) {
      nlohmann::json per_tool = nlohmann::json::array();
      for (size_t t = 0; t < per_gripper.size(); ++t) {
        const ToolPlanSummary& p = per_gripper[t];
        per_tool.push_back({{"gripper", p.gripper},
                            {"grasps", p.grasps},
                            {"kept", std::count_if(result->grasps.begin(), result->grasps.end(),
                                                   [t](const GraspCandidate& g) {
                                                     return g.tool == static_cast<int>(t);
                                                   })},
                            {"isf_runs", p.isf_runs},
                            {"stop_reason", p.stop_reason},
                            {"plan_ms", p.plan_s * 1e3}});
      }
      summary["summary"]["per_gripper"] = per_tool;
    }
    if (const ScenePreparationTimes& t = result->prepare_times; t.total_ms > 0.0) {
      // In-process plans only: the server's summary carries the total.
      summary["summary"]["prepare_breakdown_ms"] = {{"thin", t.thin_ms},
                                                    {"normals", t.normals_ms},
                                                    {"region", t.region_ms},
                                                    {"index", t.index_ms},
                                                    {"obstacles", t.obstacles_ms}};
    }
    std::printf("%s\n", summary.dump().c_str());
    return 0;
  }
  std::printf("%-4s %-28s %-30s %8s %9s %8s %7s %8s %8s%s\n", "rank", "position_m",
              "quaternion_wxyz", "width_mm", "fit_rms_mm", "coverage", "score", "tilt_deg",
              "slide_mm", tool_set ? "  gripper" : "");
  for (const GraspCandidate& g : result->grasps) {
    const Eigen::Quaterniond q(g.X_CG.linear());
    const Eigen::Vector3d p = g.X_CG.translation();
    std::printf(
        "%-4d %8.4f %8.4f %8.4f   %6.3f %6.3f %6.3f %6.3f %8.2f %9.3f %8.2f %7.3f %8.0f "
        "%8.0f%s%s\n",
        g.rank, p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), g.width * 1e3,
        g.point_to_plane_rms * 1e3, g.coverage, g.score, g.family_tilt * 180.0 / M_PI,
        g.family_slide * 1e3, tool_set ? "  " : "",
        tool_set ? models[static_cast<size_t>(g.tool)]->name().c_str() : "");
  }
  for (const ToolPlanSummary& p : per_gripper) {
    std::printf("gripper %-10s %2d grasps, %3d ISF runs, %6.1f ms, stop: %s\n", p.gripper.c_str(),
                p.grasps, p.isf_runs, p.plan_s * 1e3, p.stop_reason.c_str());
  }
  std::printf(
      "%zu grasps (%d family members: tilted, spun or slid; %s explorer, %d ISF runs, %d "
      "duplicates, "
      "stop: %s)\n",
      result->grasps.size(), result->tilted_grasps, result->explorer.c_str(), result->isf_runs,
      result->duplicates, result->stop_reason.c_str());
  if (result->short_list_runs) {
    std::printf("short of %d grasps after the first ISF runs: planned on to short_list_isf_runs\n",
                request.options.max_grasps);
  }
  if (result->grasps.empty()) std::printf("%s\n", result->no_grasp_reason.c_str());
  std::printf("time: prepare %.1f ms, first grasp %.1f ms, plan %.1f ms, total %.1f ms\n",
              result->prepare_ms, result->first_grasp_ms, result->total_ms, total_ms);
  if (const ScenePreparationTimes& t = result->prepare_times; t.total_ms > 0.0) {
    // In-process plans only: the server's summary carries the total.
    std::printf(
        "prepare: thin %.1f ms, normals %.1f ms, region %.1f ms, index %.1f ms, "
        "obstacles %.1f ms\n",
        t.thin_ms, t.normals_ms, t.region_ms, t.index_ms, t.obstacles_ms);
  }
  if (!result->rejections.empty()) {
    std::printf("rejected:");
    for (const auto& [reason, n] : result->rejections) std::printf(" %s=%d", reason.c_str(), n);
    std::printf("\n");
  }
  return 0;
}

}  // namespace
}  // namespace fitgrasp

int main(int argc, char** argv) {
  CLI::App app{"fitgrasp: grasp planning for customized parallel-jaw grippers"};
  app.require_subcommand(1);
  fitgrasp::FitArgs fit;
  fit.mesh = fitgrasp::DataPath("data/demo/stepped_shaft.stl");
  fit.gripper = fitgrasp::DataPath("grippers/default/gripper.yaml");
  CLI::App* fit_cmd = app.add_subcommand("fit", "Fit the gripper to one object from N seeds (ISF)");
  fit_cmd->add_option("--mesh", fit.mesh, "Object mesh (STL/OBJ/PLY), sampled into a cloud")
      ->capture_default_str();
  fit_cmd->add_option("--cloud", fit.cloud,
                      "Object point cloud (PCD/PLY, metres) instead of a mesh");
  fit_cmd->add_option("--unit-scale", fit.unit_scale, "Multiply coordinates (0.001 for mm files)")
      ->capture_default_str();
  fit_cmd->add_option("--spacing", fit.spacing, "Mesh sampling spacing, metres")
      ->capture_default_str();
  fit_cmd->add_option("--gripper", fit.gripper, "Gripper YAML")->capture_default_str();
  fit_cmd->add_option("--seeds", fit.seeds, "Number of ISF starts")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  fit_cmd->add_option("--seed", fit.seed, "Random seed (same seed, same output)")
      ->capture_default_str();
  fit_cmd->add_flag("--json", fit.json, "One JSON object per fit, then a summary object");
  fitgrasp::PlanArgs plan;
  plan.grippers = {fitgrasp::DataPath("grippers/default/gripper.yaml")};
  CLI::App* plan_cmd = app.add_subcommand("plan", "Plan collision-free grasps on a scene cloud");
  plan_cmd->add_option("--scene", plan.scene,
                       "Simulator scene folder (cloud + bin model); default: the bundled demo");
  plan_cmd->add_option("--cloud", plan.cloud, "Scene cloud (PCD/PLY, metres, camera frame)");
  plan_cmd->add_option("--unit-scale", plan.unit_scale, "Multiply coordinates (0.001 for mm)")
      ->capture_default_str();
  plan_cmd
      ->add_option(
          "--gripper", plan.grippers,
          "Gripper YAML, a folder holding gripper.yaml, or a shipped gripper's name "
          "(default, flat_pad, thin_pad, narrow_pad, bore, small_bore, washer, pin, plate, bar); "
          "several "
          "(repeated or comma-separated) are a tool set: each plans, one ranked list "
          "names whose grasp is whose")
      ->delimiter(',')
      ->capture_default_str();
  plan_cmd->add_option("--explorer", plan.explorer, "baseline (k-means + guided sampling)")
      ->capture_default_str();
  plan_cmd->add_option("--max-grasps", plan.max_grasps, "Stop after N distinct grasps")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  plan_cmd->add_option("--max-isf-runs", plan.max_isf_runs, "Seed budget")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  plan_cmd->add_option("--time-budget", plan.time_budget_s, "Seconds")->capture_default_str();
  plan_cmd->add_option("--roi", plan.roi, "Region of interest xmin,ymin,zmin,xmax,ymax,zmax (m)");
  plan_cmd->add_option("--threads", plan.threads, "ISF threads (0 = all cores)")
      ->capture_default_str();
  plan_cmd->add_option("--seed", plan.seed, "Random seed (same seed, same output)")
      ->capture_default_str();
  plan_cmd->add_option("--set", plan.overrides,
                       "Planner option name=value (repeatable; see --list-options)");
  plan_cmd->add_option("--render", plan.render, "Draw the grasps over the depth view into a PNG");
  plan_cmd->add_option("--trace", plan.trace,
                       "Write every ISF run (start, fit, verdict) as JSON Lines to this file");
  bool list_options = false;
  plan_cmd->add_flag("--list-options", list_options, "List the options --set accepts and exit");
  plan_cmd->add_flag("--json", plan.json, "One JSON object per grasp, then a summary object");
  plan_cmd->add_flag("--quiet", plan.quiet, "No progress on stderr");
  plan_cmd->add_option("--server", plan.server,
                       "Plan on a running fitgrasp-server (HOST:PORT) instead of in-process; "
                       "--gripper names the server's gripper by the name in its YAML (several: "
                       "the server plans them as a tool set)");
  CLI11_PARSE(app, argc, argv);
  if (fit_cmd->parsed()) return fitgrasp::RunFit(fit);
  if (plan_cmd->parsed() && list_options) {
    for (const auto& o : fitgrasp::ListPlannerOverrides()) {
      std::printf("%-24s %s\n", o.name.c_str(), o.description.c_str());
    }
    return 0;
  }
  if (plan_cmd->parsed()) {
    if (plan.cloud.empty() && plan.scene.empty())
      plan.scene = fitgrasp::DataPath("data/demo/scene");
    return fitgrasp::RunPlan(plan);
  }
  return 0;
}
