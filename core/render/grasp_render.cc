#include "core/render/grasp_render.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include <opencv2/imgproc.hpp>

#include "core/image/png_file.h"
#include "core/render/label_layout.h"

namespace fitgrasp {
namespace {

std::optional<cv::Point2d> Project(const PinholeView& v, const Eigen::Vector3d& p) {
  if (p.z() <= 1e-6) return std::nullopt;
  return cv::Point2d(v.fx * p.x() / p.z() + v.cx, v.fy * p.y() / p.z() + v.cy);
}

// Convex outline of the projected vertices of `mesh` (frame G) posed by X_CG.
void DrawPart(cv::Mat& image, const PinholeView& view, const TriangleMesh& mesh,
              const Eigen::Isometry3d& X_CG, const cv::Scalar& color, int thickness) {
  std::vector<cv::Point2f> pts;
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    if (auto p = Project(view, X_CG * Eigen::Vector3d(mesh.vertices.col(i)))) {
      pts.emplace_back(static_cast<float>(p->x), static_cast<float>(p->y));
    }
  }
  if (pts.size() < 3) return;
  std::vector<cv::Point2f> hull;
  cv::convexHull(pts, hull);
  std::vector<cv::Point> ihull;
  for (const cv::Point2f& h : hull) ihull.emplace_back(cvRound(h.x), cvRound(h.y));
  cv::polylines(image, ihull, /*isClosed=*/true, color, thickness, cv::LINE_AA);
}

}  // namespace

PinholeView FitView(const PointCloud& cloud, int max_width, int max_height) {
  PinholeView v;
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    if (p.z() <= 1e-6) continue;
    x_min = std::min(x_min, p.x() / p.z());
    x_max = std::max(x_max, p.x() / p.z());
    y_min = std::min(y_min, p.y() / p.z());
    y_max = std::max(y_max, p.y() / p.z());
  }
  if (!(x_max > x_min) || !(y_max > y_min)) return v;
  const double f = 0.95 * std::min(max_width / (x_max - x_min), max_height / (y_max - y_min));
  v.fx = v.fy = f;
  v.width = std::max(16, static_cast<int>(std::ceil(f * (x_max - x_min) / 0.95)));
  v.height = std::max(16, static_cast<int>(std::ceil(f * (y_max - y_min) / 0.95)));
  v.cx = 0.5 * v.width - f * 0.5 * (x_min + x_max);
  v.cy = 0.5 * v.height - f * 0.5 * (y_min + y_max);
  return v;
}

namespace {

// Rank numbers (and, when the grasps come from several grippers, the gripper's name) beside
// the first `n` grasps, best first, where they do not cover one another (PlaceLabels); a label
// moved off its place gets a thin line to its grasp. Drawn last, over every outline.
void DrawLabels(cv::Mat& image, const PinholeView& view,
                const std::vector<const GripperModel*>& grippers,
                const std::vector<GraspCandidate>& grasps, int n,
                const GraspRenderOptions& options) {
  constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
  constexpr double kScale = 0.5;
  const bool several = std::any_of(grasps.begin(), grasps.begin() + n,
                                   [&](const auto& g) { return g.tool != grasps.front().tool; });
  std::vector<std::string> texts;
  std::vector<Eigen::Vector2d> anchors, sizes;
  std::vector<int> baselines;
  for (int k = 0; k < n; ++k) {
    const GraspCandidate& g = grasps[static_cast<size_t>(k)];
    const auto c = Project(view, g.X_CG.translation());
    if (!c) continue;
    const std::string& name = grippers[static_cast<size_t>(g.tool)]->name();
    texts.push_back(options.name_tools && several ? absl::StrCat(k, " ", name) : std::to_string(k));
    int baseline = 0;
    const cv::Size size = cv::getTextSize(texts.back(), kFont, kScale, 1, &baseline);
    anchors.emplace_back(c->x, c->y);
    sizes.emplace_back(size.width + 2, size.height + baseline + 2);
    baselines.push_back(baseline);
  }
  const std::vector<LabelBox> boxes = PlaceLabels(anchors, sizes, view.width, view.height);
  for (size_t i = 0; i < boxes.size(); ++i) {
    const Eigen::Vector2d& tl = boxes[i].top_left;
    const Eigen::Vector2d& a = anchors[i];
    const Eigen::Vector2d box_centre = tl + 0.5 * boxes[i].size;
    if ((box_centre - a).norm() > 0.5 * boxes[i].size.norm() + 8.0) {
      const Eigen::Vector2d end(std::clamp(a.x(), tl.x(), tl.x() + boxes[i].size.x()),
                                std::clamp(a.y(), tl.y(), tl.y() + boxes[i].size.y()));
      cv::line(image, cv::Point2d(a.x(), a.y()), cv::Point2d(end.x(), end.y()),
               cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
    }
    // On a dark box: white text over the green and yellow outlines is hard to read.
    cv::rectangle(image, cv::Point2d(tl.x(), tl.y()),
                  cv::Point2d(tl.x() + boxes[i].size.x(), tl.y() + boxes[i].size.y()),
                  cv::Scalar(30, 30, 30), cv::FILLED);
    const cv::Point2d origin(tl.x() + 1, tl.y() + boxes[i].size.y() - 1 - baselines[i]);
    cv::putText(image, texts[i], origin, kFont, kScale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

}  // namespace

absl::Status RenderGrasps(const PointCloud& cloud, const GripperModel& gripper,
                          const std::vector<GraspCandidate>& grasps, const PinholeView& view,
                          const std::string& png_path, const GraspRenderOptions& options) {
  std::vector<GraspCandidate> own = grasps;
  for (GraspCandidate& g : own) g.tool = 0;  // One gripper: the labels name none (DrawLabels).
  return RenderGrasps(cloud, std::vector<const GripperModel*>{&gripper}, own, view, png_path,
                      options);
}

absl::Status RenderGrasps(const PointCloud& cloud, const std::vector<const GripperModel*>& grippers,
                          const std::vector<GraspCandidate>& grasps, const PinholeView& view,
                          const std::string& png_path, const GraspRenderOptions& options) {
  if (cloud.empty()) return absl::InvalidArgumentError("cannot render an empty cloud");
  for (const GraspCandidate& g : grasps) {
    if (g.tool < 0 || g.tool >= static_cast<int>(grippers.size()) ||
        grippers[static_cast<size_t>(g.tool)] == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("grasp of rank ", g.rank, " names tool ", g.tool, " of ", grippers.size()));
    }
  }
  // Z-buffer of splatted points.
  cv::Mat depth(view.height, view.width, CV_32F,
                cv::Scalar(std::numeric_limits<float>::infinity()));
  double z_near = std::numeric_limits<double>::infinity(), z_far = 0.0;
  const int r = std::max(0, options.point_radius_px);
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    const auto uv = Project(view, p);
    if (!uv) continue;
    const int u = cvRound(uv->x), w = cvRound(uv->y);
    for (int dv = -r; dv <= r; ++dv) {
      for (int du = -r; du <= r; ++du) {
        const int x = u + du, y = w + dv;
        if (x < 0 || y < 0 || x >= view.width || y >= view.height) continue;
        float& d = depth.at<float>(y, x);
        d = std::min(d, static_cast<float>(p.z()));
      }
    }
    z_near = std::min(z_near, p.z());
    z_far = std::max(z_far, p.z());
  }
  cv::Mat gray(view.height, view.width, CV_8U, cv::Scalar(0));
  const double span = std::max(1e-6, z_far - z_near);
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const float d = depth.at<float>(y, x);
      if (std::isfinite(d))
        gray.at<uint8_t>(y, x) = static_cast<uint8_t>(255.0 - 254.0 * (d - z_near) / span);
    }
  }
  cv::Mat image;
  cv::applyColorMap(gray, image, cv::COLORMAP_JET);
  image.setTo(cv::Scalar(0, 0, 0), gray == 0);
  // Grasps, worst first so the best is drawn on top.
  const int n = std::min<int>(options.max_grasps, static_cast<int>(grasps.size()));
  for (int k = n - 1; k >= 0; --k) {
    const GraspCandidate& g = grasps[static_cast<size_t>(k)];
    const double t = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
    const cv::Scalar color(40, 255, 40 + 215 * t);  // BGR: green to yellow.
    const int thickness = k == 0 ? 3 : 2;
    const GripperModel& gripper = *grippers[static_cast<size_t>(g.tool)];
    const GripperSpec& spec = gripper.spec();
    for (int f = 0; f < 2; ++f) {
      DrawPart(image, view, spec.fingers[static_cast<size_t>(f)].body,
               g.X_CG * gripper.FingerOffset(f, g.width), color, thickness);
    }
    for (const GripperBox& b : spec.palm_boxes)
      DrawPart(image, view, MeshOfBox(b), g.X_CG, color, 1);
    if (auto c = Project(view, g.X_CG.translation())) {
      cv::circle(image, *c, 3, cv::Scalar(255, 255, 255), -1, cv::LINE_AA);
    }
  }
  if (options.labels) DrawLabels(image, view, grippers, grasps, n, options);
  if (!options.title.empty()) {
    cv::rectangle(image, cv::Rect(0, 0, view.width, 22), cv::Scalar(30, 30, 30), cv::FILLED);
    cv::putText(image, options.title, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return WritePng(png_path, image);
}

}  // namespace fitgrasp
