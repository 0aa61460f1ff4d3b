#include "tests/core/evaluation/synthetic_scene.h"

#include <cstdio>
#include <cstdlib>

#include "absl/strings/str_format.h"
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/common/status_macros.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_primitives.h"
#include "core/image/png_file.h"
#include "core/sim/bin_model.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp::testing {
namespace {

constexpr double kCameraHeight = 0.7;  // m above the bin floor.

Eigen::Isometry3d CameraPose() {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WC.translation() = Eigen::Vector3d(0.0, 0.0, kCameraHeight);
  return X_WC;
}

void Demand(const absl::Status& status) {
  if (!status.ok()) {
    const std::string message(status.message());
    std::fprintf(stderr, "synthetic scene: %s\n", message.c_str());
    std::abort();
  }
}

}  // namespace

std::filesystem::path FreshTempDir(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test =
      info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "none";
  std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("fitgrasp_eval_" + test) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

SceneDescription SyntheticDescription(const std::vector<SyntheticObject>& objects, bool bin_mesh) {
  SceneDescription d;
  d.generator = "tests/core/evaluation/synthetic_scene";
  d.bin.mesh = bin_mesh ? "bin.stl" : "";
  for (size_t i = 0; i < objects.size(); ++i) {
    SceneObject o;
    o.id = static_cast<int>(i) + 1;
    o.name = objects[i].name;
    o.category = "test";
    o.mesh = absl::StrFormat("meshes/%s.stl", objects[i].name);
    o.X_WO = objects[i].X_WO;
    d.objects.push_back(o);
  }
  for (int c = 0; c < 2; ++c) {
    CameraDescription camera;
    camera.name = absl::StrFormat("camera_%d", c);
    camera.X_WC = CameraPose();
    camera.X_WC.translation().x() = 0.1 * c;
    camera.depth_png = absl::StrFormat("depth_%d.png", c);
    d.cameras.push_back(camera);
  }
  d.cloud = "cloud.pcd";
  return d;
}

void WriteSyntheticScene(const std::filesystem::path& folder,
                         const std::vector<SyntheticObject>& objects, bool bin_mesh) {
  const SceneDescription d = SyntheticDescription(objects, bin_mesh);
  std::filesystem::create_directories(folder / "meshes");
  for (size_t i = 0; i < objects.size(); ++i) {
    Demand(SaveMeshStl((folder / d.objects[i].mesh).string(), objects[i].mesh_O));
  }
  if (bin_mesh) {
    Demand(ValidateBin(d.bin));
    Demand(SaveMeshStl((folder / "bin.stl").string(), MakeBinMesh(d.bin)));
  }
  for (const CameraDescription& camera : d.cameras) {
    const cv::Mat depth(camera.height, camera.width, CV_16UC1,
                        cv::Scalar(kCameraHeight / camera.depth_scale));
    Demand(WritePng((folder / camera.depth_png).string(), depth));
  }
  Demand(SaveSceneDescription(d, (folder / "scene.json").string()));
}

SyntheticObject BoxObject(const std::string& name, const Eigen::Vector3d& size,
                          const Eigen::Vector3d& centre) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = centre;
  return {name, MakeBoxMesh(size), X_WO};
}

SyntheticObject CylinderObject(const std::string& name, double radius, double length,
                               const Eigen::Vector3d& centre) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = centre;
  return {name, CylinderAlongX(radius, length, 96), X_WO};
}

Eigen::Isometry3d TopDownGrasp(const Eigen::Vector3d& p_WG) { return TiltedGrasp(p_WG, 0.0); }

Eigen::Isometry3d TiltedGrasp(const Eigen::Vector3d& p_WG, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear().col(0) = Eigen::Vector3d::UnitX();
  X_WG.linear().col(1) = Eigen::Vector3d(0.0, -c, s);
  X_WG.linear().col(2) = Eigen::Vector3d(0.0, -s, -c);
  X_WG.translation() = p_WG;
  return X_WG;
}

const GripperModel& SymmetricGroovedGripper() {
  static const GripperModel* const gripper = [] {
    constexpr double kRadius = 0.010, kDepth = 0.003, kBack = 0.006, kHalfPad = 0.010;
    constexpr double kTip = 0.010, kRoot = -0.045;
    constexpr int kSegments = 24;
    const double bottom = 0.010, inner = bottom - kDepth, back = bottom + kBack;
    const double half_angle = std::acos(inner / kRadius);
    // The +y finger in (y, z), counter-clockwise; its groove from the tip side to the palm side.
    std::vector<Eigen::Vector2d> outline = {
        {inner, kRoot}, {back, kRoot}, {back, kTip}, {inner, kTip}};
    std::vector<Eigen::Vector2d> groove;
    for (int i = 0; i <= kSegments; ++i) {
      const double a = half_angle - 2.0 * half_angle * i / kSegments;
      groove.emplace_back(kRadius * std::cos(a), kRadius * std::sin(a));
      outline.push_back(groove.back());
    }
    GripperSpec spec;
    spec.name = "symmetric_grooves";
    spec.min_width = 0.010;
    spec.max_width = 0.030;
    spec.initial_width = spec.reference_width = 0.020;
    for (int f = 0; f < 2; ++f) {
      const double side = f == 0 ? -1.0 : 1.0;
      std::vector<Eigen::Vector2d> o, g;
      // Mirroring y reverses the orientation: walk the mirrored points backwards.
      for (int k = static_cast<int>(outline.size()) - 1; k >= 0 && side < 0; --k) {
        o.emplace_back(-outline[k].x(), outline[k].y());
      }
      for (int k = static_cast<int>(groove.size()) - 1; k >= 0 && side < 0; --k) {
        g.emplace_back(-groove[k].x(), groove[k].y());
      }
      if (side > 0) {
        o = outline;
        g = groove;
      }
      const Eigen::Vector3d u = Eigen::Vector3d::UnitY(), v = Eigen::Vector3d::UnitZ();
      absl::StatusOr<TriangleMesh> body = ExtrudePolygon(o, -kHalfPad, kHalfPad, u, v);
      Demand(body.status());
      spec.fingers[f] = {f == 0 ? "left" : "right", static_cast<int>(side), *body,
                         ExtrudePolyline(g, -kHalfPad, kHalfPad, u, v)};
    }
    GripperBox palm{"body", {0.050, 0.070, 0.030}, Eigen::Isometry3d::Identity()};
    palm.X_GB.translation() = Eigen::Vector3d(0, 0, -0.060);
    spec.palm_boxes.push_back(palm);
    GripperCylinder wrist{"adapter", 0.025, 0.040, Eigen::Isometry3d::Identity()};
    wrist.X_GC.translation() = Eigen::Vector3d(0, 0, -0.095);
    spec.wrist_cylinders.push_back(wrist);
    absl::StatusOr<GripperModel> model = GripperModel::Create(std::move(spec));
    Demand(model.status());
    return new GripperModel(*std::move(model));
  }();
  return *gripper;
}

std::string GraspLine(const SceneDescription& scene, const Eigen::Isometry3d& X_WG, double width) {
  const Eigen::Isometry3d X_CG = scene.CloudCamera()->X_WC.inverse() * X_WG;
  const Eigen::Quaterniond q(X_CG.linear());
  const Eigen::Vector3d p = X_CG.translation();
  return absl::StrFormat(
      R"({"position": [%.9f, %.9f, %.9f], "quaternion_wxyz": [%.9f, %.9f, %.9f, %.9f], )"
      R"("width": %.9f, "fit_error": 0.0001, "collision_free": true, "score": 1.0})",
      p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), width);
}

}  // namespace fitgrasp::testing
