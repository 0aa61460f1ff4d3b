#include "core/fitting/scene_pyramid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/strings/str_cat.h"

#include "core/geometry/voxel_filter.h"

namespace fitgrasp {

double MedianNeighborSpacing(const Eigen::Matrix3Xd& points, const NearestNeighborIndex& index,
                             int max_probes) {
  const int n = static_cast<int>(points.cols());
  if (n < 2) return 0.0;
  const int probes = std::min(n, max_probes);
  std::vector<double> d;
  d.reserve(probes);
  for (int k = 0; k < probes; ++k) {
    const int i = static_cast<int>(static_cast<int64_t>(k) * n / probes);
    const std::vector<Neighbor> nn = index.KNearest(points.col(i), 2);
    if (nn.size() == 2) d.push_back(std::sqrt(nn[1].distance_squared));
  }
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

absl::StatusOr<ScenePyramid> ScenePyramid::Build(const PointCloud& cloud,
                                                 const ScenePyramidOptions& options) {
  if (options.levels < 1 || options.levels > 8) {
    return absl::InvalidArgumentError(
        absl::StrCat("scene pyramid levels must be in [1, 8], got ", options.levels));
  }
  if (cloud.size() < 4) {
    return absl::InvalidArgumentError(
        absl::StrCat("scene cloud has ", cloud.size(), " points; ISF needs at least 4"));
  }
  if (!cloud.has_normals()) {
    return absl::InvalidArgumentError("scene cloud has no normals; estimate them first");
  }
  if (!(options.base_voxel >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("base_voxel must be >= 0, got ", options.base_voxel));
  }
  ScenePyramid pyramid;
  SceneLevel base;
  base.points = cloud.points;
  base.normals = cloud.normals;
  base.index = NearestNeighborIndex(base.points, options.backend);
  base.voxel = options.base_voxel > 0.0 ? options.base_voxel
                                        : MedianNeighborSpacing(base.points, base.index);
  if (!(base.voxel > 0.0)) base.voxel = 1e-3;
  pyramid.levels_.push_back(std::move(base));
  for (int l = 1; l < options.levels; ++l) {
    const SceneLevel& finest = pyramid.levels_.front();
    SceneLevel level;
    level.voxel = finest.voxel * std::pow(std::numbers::sqrt2, l);
    if (options.thin_coarse_levels) {
      PointCloud full;
      full.points = finest.points;
      full.normals = finest.normals;
      const PointCloud thin = VoxelThin(full, level.voxel);
      level.points = thin.points;
      level.normals = thin.normals;
    } else {
      level.points = finest.points;
      level.normals = finest.normals;
    }
    level.index = NearestNeighborIndex(level.points, options.backend);
    pyramid.levels_.push_back(std::move(level));
  }
  return pyramid;
}

const SceneLevel& ScenePyramid::level(int l) const {
  return levels_[static_cast<size_t>(std::clamp(l, 0, num_levels() - 1))];
}

}  // namespace fitgrasp
