#include "core/planning/planning_scene.h"

#include <chrono>
#include <cmath>

#include "absl/strings/str_format.h"

#include "core/common/status_macros.h"
#include "core/geometry/voxel_filter.h"

namespace fitgrasp {

absl::Status Validate(const ScenePreparationOptions& o) {
  if (!(o.voxel >= 0.0) || o.voxel > 0.05) {
    return absl::InvalidArgumentError(
        absl::StrFormat("scene.voxel must be in [0, 0.05] m, got %g", o.voxel));
  }
  if (!(o.bin_sample_spacing > 0.0) || !(o.obstacle_cell > 0.0)) {
    return absl::InvalidArgumentError(
        "scene.bin_sample_spacing and scene.obstacle_cell must be > 0");
  }
  return absl::OkStatus();
}

absl::StatusOr<PlanningScene> PlanningScene::Build(const PointCloud& cloud_C,
                                                   const std::optional<AlignedBox>& roi_C,
                                                   const std::optional<BinModel>& bin,
                                                   const ScenePreparationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  FITGRASP_RETURN_IF_ERROR(Validate(options));
  FITGRASP_RETURN_IF_ERROR(ValidateSceneCloud(cloud_C, options.limits));
  if (roi_C) {
    if (!roi_C->min.allFinite() || !roi_C->max.allFinite() || roi_C->IsEmpty()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "region of interest is empty or not finite: min (%g, %g, %g), max (%g, %g, %g)",
          roi_C->min.x(), roi_C->min.y(), roi_C->min.z(), roi_C->max.x(), roi_C->max.y(),
          roi_C->max.z()));
    }
  }
  if (bin) FITGRASP_RETURN_IF_ERROR(Validate(*bin));

  PointCloud cloud = options.voxel > 0.0 ? VoxelThin(cloud_C, options.voxel) : cloud_C;
  cloud.sensor_origin = cloud_C.sensor_origin;
  bool estimated = false;
  if (!cloud.has_normals()) {
    NormalEstimationOptions normals = options.normals;
    if (!normals.viewpoint)
      normals.viewpoint = cloud_C.sensor_origin.value_or(Eigen::Vector3d::Zero());
    FITGRASP_ASSIGN_OR_RETURN(cloud.normals, EstimateNormals(cloud, normals));
    estimated = true;
  }
  PointCloud region = roi_C ? CropToBox(cloud, *roi_C) : cloud;
  if (region.size() < 10) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the region of interest holds %d points of the %d-point cloud; at least 10 are needed",
        region.size(), cloud.size()));
  }
  FITGRASP_ASSIGN_OR_RETURN(ScenePyramid pyramid, ScenePyramid::Build(cloud, options.pyramid));
  Eigen::Matrix3Xd obstacles = cloud.points;
  if (bin) {
    const Eigen::Matrix3Xd walls = SampleBinSurfaces(*bin, options.bin_sample_spacing);
    obstacles.conservativeResize(3, cloud.size() + walls.cols());
    obstacles.rightCols(walls.cols()) = walls;
  }
  PlanningScene scene(std::move(cloud), std::move(region), std::move(pyramid),
                      SceneCollisionChecker(obstacles, options.obstacle_cell));
  scene.roi_ = roi_C;
  scene.seed_region_ = scene.region_;
  if (options.exclude_support_plane) {
    scene.support_plane_ = FindDominantPlane(scene.region_.points, options.support_plane);
    if (scene.support_plane_) {
      std::vector<char> on_plane(static_cast<size_t>(scene.region_.size()), 0);
      for (const int i : scene.support_plane_->inliers) on_plane[static_cast<size_t>(i)] = 1;
      std::vector<int> keep;
      for (int i = 0; i < scene.region_.size(); ++i) {
        if (!on_plane[static_cast<size_t>(i)]) keep.push_back(i);
      }
      // A region that is all plane (an empty table) keeps its points: seeds there fail honestly.
      if (keep.size() >= 10) scene.seed_region_ = SelectPoints(scene.region_, keep);
    }
  }
  scene.input_points_ = cloud_C.size();
  scene.estimated_normals_ = estimated;
  scene.prepare_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return scene;
}

}  // namespace fitgrasp
