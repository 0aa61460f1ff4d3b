// fitgrasp: the command-line front end.
//
//   fitgrasp fit [--mesh FILE | --cloud FILE] [--gripper FILE] [--seeds N] [--seed S] [--json]
//
// `fit` runs ISF (the paper's Alg. 1) of a gripper on one object from N seeds and prints every
// fit: pose, width, errors, contact coverage, iterations and time.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/common/data_path.h"
#include "core/fitting/isf.h"
#include "core/geometry/cloud_io.h"
#include "core/geometry/cloud_validation.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_sampling.h"
#include "core/geometry/normal_estimation.h"
#include "core/gripper/gripper_yaml.h"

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
  auto gripper = LoadGripper(args.gripper);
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
    std::printf("%-4s %-22s %8s %10s %9s %8s %6s %8s\n", "seed", "outcome", "width_mm",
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
      std::printf("%-4d %-22s %8.2f %10.3f %9.2f %8.4f %6d %8.2f\n", s,
                  IsfOutcomeName(fit->outcome), fit->width * 1e3, fit->point_to_plane_rms * 1e3,
                  fit->coverage, fit->normal_error, fit->total_iterations, ms);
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
  CLI11_PARSE(app, argc, argv);
  if (fit_cmd->parsed()) return fitgrasp::RunFit(fit);
  return 0;
}
