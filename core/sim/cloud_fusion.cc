#include "core/sim/cloud_fusion.h"

#include "absl/strings/str_cat.h"

#include "core/geometry/normal_estimation.h"
#include "core/geometry/voxel_filter.h"

namespace fitgrasp {

PointCloud DepthImageToCloud(const DepthImage& image, const CameraDescription& camera) {
  PointCloud cloud;
  cloud.frame_id = camera.name;
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  cloud.points.resize(3, image.valid_count());
  cloud.labels.reserve(static_cast<size_t>(cloud.points.cols()));
  Eigen::Index n = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const size_t k = image.index(u, v);
      const double z = image.depth[k];
      if (z <= 0.0) continue;
      cloud.points.col(n++) =
          Eigen::Vector3d((u - camera.cx) / camera.fx * z, (v - camera.cy) / camera.fy * z, z);
      cloud.labels.push_back(image.label[k]);
    }
  }
  return cloud;
}

absl::Status Validate(const CloudFusionOptions& o) {
  if (o.normal_neighbors < 3 || o.normal_neighbors > 200) {
    return absl::InvalidArgumentError(
        absl::StrCat("fusion normal_neighbors = ", o.normal_neighbors, "; expected 3 .. 200"));
  }
  if (!(o.voxel >= 0.0 && o.voxel < 0.1)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fusion voxel = ", o.voxel, " m; expected [0, 0.1)"));
  }
  if (o.threads < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("fusion threads = ", o.threads, "; expected >= 1"));
  }
  return absl::OkStatus();
}

absl::StatusOr<PointCloud> FuseCameraClouds(const std::vector<DepthImage>& images,
                                            const std::vector<CameraDescription>& cameras,
                                            int target, const CloudFusionOptions& options) {
  if (absl::Status s = Validate(options); !s.ok()) return s;
  if (images.size() != cameras.size() || images.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("fusion needs one image per camera, got ",
                                                   images.size(), " images and ", cameras.size(),
                                                   " cameras"));
  }
  if (target < 0 || target >= static_cast<int>(cameras.size())) {
    return absl::InvalidArgumentError(
        absl::StrCat("fusion target camera ", target, " out of range 0 .. ", cameras.size() - 1));
  }
  const Eigen::Isometry3d X_TW = cameras[target].X_WC.inverse();
  PointCloud fused;
  fused.frame_id = cameras[target].name;
  fused.sensor_origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Matrix3Xd> points, normals;
  for (size_t i = 0; i < images.size(); ++i) {
    const CameraDescription& camera = cameras[i];
    if (images[i].width != camera.width || images[i].height != camera.height) {
      return absl::InvalidArgumentError(absl::StrCat("image ", i, " is ", images[i].width, "x",
                                                     images[i].height, " but camera '", camera.name,
                                                     "' is ", camera.width, "x", camera.height));
    }
    PointCloud view = DepthImageToCloud(images[i], camera);
    if (options.crop_W) {
      const Eigen::Matrix3Xd p_W = camera.X_WC * view.points;
      std::vector<int> inside;
      for (int p = 0; p < view.size(); ++p) {
        if (options.crop_W->Contains(p_W.col(p))) inside.push_back(p);
      }
      view = SelectPoints(view, inside);
    }
    if (options.voxel > 0.0) view = VoxelThin(view, options.voxel);
    if (view.size() < 3) continue;
    absl::StatusOr<Eigen::Matrix3Xd> n_C =
        EstimateNormals(view, {.k_neighbors = options.normal_neighbors,
                               .viewpoint = Eigen::Vector3d::Zero(),
                               .threads = options.threads});
    if (!n_C.ok()) return n_C.status();
    const Eigen::Isometry3d X_TC = X_TW * camera.X_WC;
    points.push_back(X_TC * view.points);
    normals.push_back(X_TC.linear() * *n_C);
    fused.labels.insert(fused.labels.end(), view.labels.begin(), view.labels.end());
  }
  Eigen::Index total = 0;
  for (const Eigen::Matrix3Xd& p : points) total += p.cols();
  if (total == 0) return absl::InvalidArgumentError("no camera returned any depth");
  fused.points.resize(3, total);
  fused.normals.resize(3, total);
  Eigen::Index at = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    fused.points.middleCols(at, points[i].cols()) = points[i];
    fused.normals.middleCols(at, normals[i].cols()) = normals[i];
    at += points[i].cols();
  }
  if (options.voxel > 0.0) {
    PointCloud thinned = VoxelThin(fused, options.voxel);
    thinned.frame_id = fused.frame_id;
    thinned.sensor_origin = fused.sensor_origin;
    return thinned;
  }
  return fused;
}

}  // namespace fitgrasp
