#pragma once

#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/geometry/point_cloud.h"
#include "core/sim/depth_image.h"
#include "core/sim/scene_description.h"

namespace fitgrasp {

/// The returns of `image` back-projected through `camera`'s pinhole, in that camera's frame C
/// (p_CP = z·((u − cx)/fx, (v − cy)/fy, 1)), with their labels; unorganized; sensor origin 0.
PointCloud DepthImageToCloud(const DepthImage& image, const CameraDescription& camera);

/// Options for FuseCameraClouds.
struct CloudFusionOptions {
  /// Neighbours for each camera's PCA normals (>= 3).
  int normal_neighbors = 16;
  /// Edge of the voxel grid that thins the fused cloud where the views overlap, metres (>= 0;
  /// 0 keeps every point). Thinning keeps real points with their normals and labels.
  double voxel = 0.0015;
  int threads = 2;  ///< Threads for normal estimation (>= 1).
  /// When set, only points inside this world-frame box are kept (a robot cell crops its cloud to
  /// the bin); cropping and thinning happen per camera before its normals are estimated.
  std::optional<AlignedBox> crop_W = std::nullopt;
};

/// Checks every field. Errors: kInvalidArgument naming the field and value.
absl::Status Validate(const CloudFusionOptions& options);

/// One cloud from several cameras: per camera, back-projection, the optional crop, voxel
/// thinning, and normals estimated on that camera's own points and oriented toward that camera;
/// then everything mapped into the frame of `cameras[target]` (X_TC = X_WT⁻¹·X_WC) and thinned
/// again where the views overlap. The result has normals and labels,
/// frame_id = the target camera's name and sensor_origin = 0 (that camera). Errors:
/// kInvalidArgument for mismatched sizes, a bad target index or options, or no return at all.
absl::StatusOr<PointCloud> FuseCameraClouds(const std::vector<DepthImage>& images,
                                            const std::vector<CameraDescription>& cameras,
                                            int target, const CloudFusionOptions& options = {});

}  // namespace fitgrasp
