#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace fitgrasp {

/// A plane n·p + d = 0 (unit n) and the indices of the points within the fit's distance.
struct PlaneFit {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  std::vector<int> inliers;
};

/// Options for FindDominantPlane.
struct PlaneSegmentationOptions {
  double distance = 0.003;   ///< Inlier distance, metres.
  int max_iterations = 200;  ///< RANSAC iterations.
  /// Report a plane only if it holds at least this fraction of the points.
  double min_inlier_fraction = 0.2;
};

/// The plane with most inliers among `points` (3xN), by PCL's RANSAC (fixed internal seed, so
/// deterministic), or nullopt when none holds min_inlier_fraction of the points.
std::optional<PlaneFit> FindDominantPlane(const Eigen::Matrix3Xd& points,
                                          const PlaneSegmentationOptions& options = {});

}  // namespace fitgrasp
