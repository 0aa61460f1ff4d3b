#pragma once

#include <optional>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// Options for EstimateNormals.
struct NormalEstimationOptions {
  /// Neighbours used per point for the PCA plane fit (>= 3). Ignored when `radius` > 0.
  int k_neighbors = 16;
  /// Neighbourhood radius, metres; 0 = use `k_neighbors`.
  double radius = 0.0;
  /// Viewpoint the normals are flipped toward, in the cloud's frame. Unset: the cloud's
  /// sensor_origin, or the frame origin (a camera cloud) when that is unset too.
  std::optional<Eigen::Vector3d> viewpoint = std::nullopt;
  /// Threads for PCL's OpenMP estimator (>= 1).
  int threads = 1;

  bool operator==(const NormalEstimationOptions&) const = default;
};

/// Unit normals (3xN) for `cloud` by PCA over neighbourhoods (PCL NormalEstimationOMP), oriented
/// toward the viewpoint: a single view cannot be oriented by "away from the centroid". Points
/// whose neighbourhood is degenerate get the direction toward the viewpoint. Errors:
/// kInvalidArgument for fewer than 3 points or bad options.
absl::StatusOr<Eigen::Matrix3Xd> EstimateNormals(const PointCloud& cloud,
                                                 const NormalEstimationOptions& options = {});

}  // namespace fitgrasp
