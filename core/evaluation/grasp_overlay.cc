#include "core/evaluation/grasp_overlay.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "absl/strings/str_cat.h"
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/status_macros.h"
#include "core/image/png_file.h"

namespace fitgrasp {
namespace {

// The depth image in a jet colormap, near red and far blue, no-return pixels black.
cv::Mat JetDepth(const cv::Mat& raw, double scale, const GraspOverlayOptions& options) {
  double lowest = 0.0;
  double highest = 0.0;
  cv::minMaxLoc(raw, nullptr, &highest);
  cv::Mat valid = raw > 0;
  cv::minMaxLoc(raw, &lowest, nullptr, nullptr, nullptr, valid);
  const double near = options.near_depth > 0.0 ? options.near_depth : lowest * scale;
  double far = options.far_depth > 0.0 ? options.far_depth : highest * scale;
  if (!(far > near)) far = near + 1e-3;
  cv::Mat depth;
  raw.convertTo(depth, CV_64F, scale);
  cv::Mat level;
  // 255 at `near`, 0 at `far`: jet's red end is near.
  depth.convertTo(level, CV_8U, -255.0 / (far - near), 255.0 * far / (far - near));
  cv::Mat colour;
  cv::applyColorMap(level, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(0, 0, 0), ~valid);
  return colour;
}

// The gripper's part meshes in G at `width`.
std::vector<TriangleMesh> PartMeshes(const GripperModel& gripper, double width) {
  std::vector<TriangleMesh> parts;
  parts.reserve(2 + gripper.spec().palm_boxes.size() + gripper.spec().palm_meshes.size() +
                gripper.spec().wrist_cylinders.size());
  for (int f = 0; f < 2; ++f) {
    parts.push_back(TransformMesh(gripper.spec().fingers[f].body, gripper.FingerOffset(f, width)));
  }
  for (const GripperBox& box : gripper.spec().palm_boxes) parts.push_back(MeshOfBox(box));
  for (const TriangleMesh& mesh : gripper.spec().palm_meshes) parts.push_back(mesh);
  for (const GripperCylinder& c : gripper.spec().wrist_cylinders) {
    parts.push_back(MeshOfCylinder(c, 24));
  }
  return parts;
}

std::string ShortReason(const std::string& reason) {
  constexpr size_t kMaxLength = 28;
  return reason.size() <= kMaxLength ? reason : reason.substr(0, kMaxLength - 2) + "..";
}

}  // namespace

absl::Status Validate(const GraspOverlayOptions& options) {
  if (options.line_thickness_px < 1 || options.line_thickness_px > 10) {
    return absl::InvalidArgumentError(
        absl::StrCat("line_thickness_px must be in [1, 10], got ", options.line_thickness_px));
  }
  if (!std::isfinite(options.near_depth) || !std::isfinite(options.far_depth)) {
    return absl::InvalidArgumentError(absl::StrCat("near_depth and far_depth must be finite, got ",
                                                   options.near_depth, " and ", options.far_depth));
  }
  return absl::OkStatus();
}

absl::Status DrawGraspOverlay(const GroundTruthScene& scene, const GripperModel& gripper,
                              const SceneEvaluation& evaluation, const std::string& png_path,
                              const GraspOverlayOptions& options) {
  return DrawGraspOverlay(scene,
                          std::vector<const GripperModel*>(evaluation.verdicts.size(), &gripper),
                          evaluation, png_path, options);
}

absl::Status DrawGraspOverlay(const GroundTruthScene& scene,
                              const std::vector<const GripperModel*>& grippers,
                              const SceneEvaluation& evaluation, const std::string& png_path,
                              const GraspOverlayOptions& options) {
  if (absl::Status valid = Validate(options); !valid.ok()) return valid;
  if (grippers.size() != evaluation.verdicts.size() ||
      std::find(grippers.begin(), grippers.end(), nullptr) != grippers.end()) {
    return absl::InvalidArgumentError(absl::StrCat("the overlay needs one gripper per grasp, got ",
                                                   grippers.size(), " for ",
                                                   evaluation.verdicts.size(), " grasps"));
  }
  const CameraDescription& camera = scene.cloud_camera();
  if (camera.depth_png.empty()) {
    return absl::FailedPreconditionError(
        absl::StrCat("scene '", scene.folder(), "': camera '", camera.name, "' has no depth_png"));
  }
  const std::string depth_path =
      (std::filesystem::path(scene.folder()) / camera.depth_png).string();
  absl::StatusOr<cv::Mat> read = ReadPng(depth_path);  // kNotFound naming it when missing.
  if (!read.ok()) return read.status();
  try {
    const cv::Mat& raw = *read;
    if (raw.empty() || raw.type() != CV_16UC1 || raw.cols != camera.width ||
        raw.rows != camera.height) {
      return absl::InvalidArgumentError(absl::StrCat("depth image '", depth_path,
                                                     "' must be a 16-bit single-channel PNG of ",
                                                     camera.width, "x", camera.height, " pixels"));
    }
    cv::Mat image = JetDepth(raw, camera.depth_scale, options);
    const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
    auto project = [&camera](const Eigen::Vector3d& p_C) {
      return cv::Point2f(static_cast<float>(camera.fx * p_C.x() / p_C.z() + camera.cx),
                         static_cast<float>(camera.fy * p_C.y() / p_C.z() + camera.cy));
    };
    for (size_t i = 0; i < evaluation.verdicts.size(); ++i) {
      const GraspVerdict& v = evaluation.verdicts[i];
      const cv::Scalar colour = v.success ? cv::Scalar(40, 220, 40) : cv::Scalar(40, 40, 240);
      const Eigen::Isometry3d X_CG = X_CW * v.X_WG;
      for (const TriangleMesh& part : PartMeshes(*grippers[i], v.width)) {
        std::vector<cv::Point2f> pixels;
        for (int k = 0; k < part.num_vertices(); ++k) {
          const Eigen::Vector3d p_C = X_CG * part.vertices.col(k);
          if (p_C.z() > 1e-3) pixels.push_back(project(p_C));
        }
        if (pixels.size() < 3) continue;
        std::vector<cv::Point2f> hull;
        cv::convexHull(pixels, hull);
        std::vector<cv::Point> outline(hull.begin(), hull.end());
        cv::polylines(image, outline, /*isClosed=*/true, colour, options.line_thickness_px,
                      cv::LINE_AA);
      }
      const Eigen::Vector3d p_C = X_CG.translation();
      if (options.labels && p_C.z() > 1e-3) {
        const cv::Point2f at = project(p_C);
        const std::string text = absl::StrCat(i, " ", v.success ? "ok" : ShortReason(v.reason));
        cv::putText(image, text, cv::Point(static_cast<int>(at.x) + 6, static_cast<int>(at.y)),
                    cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
        cv::putText(image, text, cv::Point(static_cast<int>(at.x) + 6, static_cast<int>(at.y)),
                    cv::FONT_HERSHEY_SIMPLEX, 0.35, colour, 1, cv::LINE_AA);
        cv::circle(image, at, 2, colour, cv::FILLED);
      }
    }
    FITGRASP_RETURN_IF_ERROR(WritePng(png_path, image));
  } catch (const cv::Exception& e) {
    return absl::InternalError(
        absl::StrCat("OpenCV failed on overlay '", png_path, "': ", e.what()));
  }
  return absl::OkStatus();
}

}  // namespace fitgrasp
