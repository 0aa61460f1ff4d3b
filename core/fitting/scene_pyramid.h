#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/nearest_neighbor_index.h"
#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// Options for ScenePyramid::Build.
struct ScenePyramidOptions {
  /// Levels (Alg. 1's L), 1..8. Level l is thinned on a voxel of base_voxel · 2^(l/2), matching
  /// the finger samples' 1/2^l thinning.
  int levels = 4;
  /// Spacing of the level-0 cloud, metres; 0 = estimate (median nearest-neighbour distance).
  double base_voxel = 0.0;
  /// Thin coarse levels (faster matching there). When false every level is the full cloud.
  bool thin_coarse_levels = true;
  /// Which k-d tree backs the levels.
  NnBackend backend = NnBackend::kNanoflann;
};

/// One level: points with outward unit normals (the object/scene surface ∂O), and their index.
struct SceneLevel {
  Eigen::Matrix3Xd points;
  Eigen::Matrix3Xd normals;
  double voxel = 0.0;  ///< Approximate point spacing at this level, metres.
  NearestNeighborIndex index{Eigen::Matrix3Xd()};
};

/// The scene surface ISF fits to, indexed once per request at every pyramid level and then
/// shared read-only by all ISF runs (thread-safe). Movable, not copyable.
class ScenePyramid {
 public:
  /// `cloud` must have unit normals (oriented out of the surface, toward the sensor).
  /// Errors: kInvalidArgument when normals are missing or the cloud has fewer than 4 points.
  static absl::StatusOr<ScenePyramid> Build(const PointCloud& cloud,
                                            const ScenePyramidOptions& options = {});

  int num_levels() const { return static_cast<int>(levels_.size()); }
  /// Level `l`, clamped to the coarsest level built.
  const SceneLevel& level(int l) const;
  double base_voxel() const { return levels_.front().voxel; }

 private:
  ScenePyramid() = default;
  std::vector<SceneLevel> levels_;
};

/// Median distance from a point to its nearest other point, over up to `max_probes` evenly
/// spread points of `points` (using `index`, built over `points`).
double MedianNeighborSpacing(const Eigen::Matrix3Xd& points, const NearestNeighborIndex& index,
                             int max_probes = 2000);

}  // namespace fitgrasp
