#include "core/geometry/voxel_filter.h"

#include <pcl/filters/uniform_sampling.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <numeric>

namespace fitgrasp {

std::vector<int> VoxelThinIndices(const Eigen::Matrix3Xd& points, double voxel) {
  const int n = static_cast<int>(points.cols());
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  if (!(voxel > 0.0) || n == 0) return all;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    (*cloud)[static_cast<size_t>(i)].getVector3fMap() = points.col(i).cast<float>();
  pcl::UniformSampling<pcl::PointXYZ> sampler(/*extract_removed_indices=*/true);
  sampler.setInputCloud(cloud);
  sampler.setRadiusSearch(voxel);
  pcl::PointCloud<pcl::PointXYZ> kept;
  sampler.filter(kept);
  std::vector<char> removed(static_cast<size_t>(n), 0);
  for (const auto i : *sampler.getRemovedIndices()) removed[static_cast<size_t>(i)] = 1;
  std::vector<int> out;
  out.reserve(kept.size());
  for (int i = 0; i < n; ++i) {
    if (!removed[static_cast<size_t>(i)]) out.push_back(i);
  }
  return out;
}

PointCloud VoxelThin(const PointCloud& cloud, double voxel) {
  PointCloud out = SelectPoints(cloud, VoxelThinIndices(cloud.points, voxel));
  return out;
}

}  // namespace fitgrasp
