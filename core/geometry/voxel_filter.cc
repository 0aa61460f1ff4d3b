#include "core/geometry/voxel_filter.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "absl/container/flat_hash_map.h"

namespace fitgrasp {

// One pass over the points with a hash map from voxel to the best point so far. Same result as
// PCL's UniformSampling (voxels aligned to multiples of `voxel`, the point nearest the centre,
// in float) and faster: PCL's std::unordered_map of leaves made thinning the
// largest step of scene preparation (15 of 25 ms on a 113k-point bin).
std::vector<int> VoxelThinIndices(const Eigen::Matrix3Xd& points, double voxel) {
  const int n = static_cast<int>(points.cols());
  std::vector<int> out;
  if (!(voxel > 0.0) || n == 0) {
    out.resize(static_cast<size_t>(n));
    std::iota(out.begin(), out.end(), 0);
    return out;
  }
  struct Best {
    int index;
    float distance_squared;
  };
  absl::flat_hash_map<std::array<int64_t, 3>, Best> best;
  best.reserve(static_cast<size_t>(n));
  // In float, as PCL computes it, so that both keep the same points on the same clouds.
  const auto leaf = static_cast<float>(voxel);
  const float inverse = 1.0f / leaf;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f p = points.col(i).cast<float>();
    const Eigen::Vector3f cell = (p * inverse).array().floor();
    const float d2 = (p - (cell + Eigen::Vector3f::Constant(0.5f)) * leaf).squaredNorm();
    const std::array<int64_t, 3> key = {static_cast<int64_t>(cell.x()),
                                        static_cast<int64_t>(cell.y()),
                                        static_cast<int64_t>(cell.z())};
    const auto [it, inserted] = best.try_emplace(key, Best{i, d2});
    if (!inserted && d2 < it->second.distance_squared) it->second = Best{i, d2};
  }
  // In input order without sorting (sorting the map's order cost as much as the map itself).
  std::vector<char> kept(static_cast<size_t>(n), 0);
  for (const auto& [key, b] : best) kept[static_cast<size_t>(b.index)] = 1;
  out.reserve(best.size());
  for (int i = 0; i < n; ++i) {
    if (kept[static_cast<size_t>(i)]) out.push_back(i);
  }
  return out;
}

PointCloud VoxelThin(const PointCloud& cloud, double voxel) {
  PointCloud out = SelectPoints(cloud, VoxelThinIndices(cloud.points, voxel));
  return out;
}

}  // namespace fitgrasp
