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
  for (int i = 0; i < n; ++i) {
    pcl::PointXYZ& p = (*cloud)[static_cast<size_t>(i)];
    p.getVector3fMap() = points.col(i).cast<float>();
    // UniformSampling compares 4-D distances to a voxel centre whose w is 0: with PCL's default
    // w = 1 every squared distance becomes 1 + d^2 in float, which rounds d^2 to 1.2e-7 m^2 and
    // keeps an arbitrary point among those within about 0.3 mm of the nearest.
    p.data[3] = 0.0f;
  }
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
