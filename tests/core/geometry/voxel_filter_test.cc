#include "core/geometry/voxel_filter.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

constexpr double kVoxel = 0.004;  // m

using VoxelKey = std::tuple<int, int, int>;

VoxelKey KeyOf(const Eigen::Vector3d& p) {
  return {static_cast<int>(std::floor(p.x() / kVoxel)),
          static_cast<int>(std::floor(p.y() / kVoxel)),
          static_cast<int>(std::floor(p.z() / kVoxel))};
}

// Points scattered in random voxels, each within 0.4 voxel of its voxel's centre per axis, so
// that no point lies near a voxel face (where float rounding could move it to the next voxel).
Eigen::Matrix3Xd ClusteredPoints(int n, std::mt19937& rng) {
  std::uniform_int_distribution<int> cell(-6, 6);
  std::uniform_real_distribution<double> offset(-0.4 * kVoxel, 0.4 * kVoxel);
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d centre =
        (Eigen::Vector3d(cell(rng), cell(rng), cell(rng)) + Eigen::Vector3d::Constant(0.5)) *
        kVoxel;
    points.col(i) = centre + Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
  }
  return points;
}

TEST(VoxelFilterTest, KeepsOnePointPerOccupiedVoxel) {
  std::mt19937 rng(1);
  const Eigen::Matrix3Xd points = ClusteredPoints(3000, rng);
  std::set<VoxelKey> occupied;
  for (int i = 0; i < points.cols(); ++i) occupied.insert(KeyOf(points.col(i)));

  const std::vector<int> kept = VoxelThinIndices(points, kVoxel);

  std::set<VoxelKey> kept_voxels;
  for (const int i : kept) kept_voxels.insert(KeyOf(points.col(i)));
  EXPECT_EQ(kept.size(), occupied.size());
  EXPECT_EQ(kept_voxels, occupied);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
}

TEST(VoxelFilterTest, KeepsThePointNearestEachVoxelCentre) {
  std::mt19937 rng(2);
  const Eigen::Matrix3Xd points = ClusteredPoints(2000, rng);
  std::map<VoxelKey, double> best;  // Smallest distance to the centre per voxel.
  for (int i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i);
    const double d = (p - ((p / kVoxel).array().floor() + 0.5).matrix() * kVoxel).norm();
    auto [it, inserted] = best.try_emplace(KeyOf(p), d);
    if (!inserted) it->second = std::min(it->second, d);
  }

  const std::vector<int> kept = VoxelThinIndices(points, kVoxel);

  for (const int i : kept) {
    const Eigen::Vector3d p = points.col(i);
    const double d = (p - ((p / kVoxel).array().floor() + 0.5).matrix() * kVoxel).norm();
    EXPECT_NEAR(d, best.at(KeyOf(p)), 1e-6) << "point " << i;  // float rounding in PCL.
  }
}

TEST(VoxelFilterTest, ThinnedCloudKeepsRealPointsWithTheirNormalsAndLabels) {
  std::mt19937 rng(3);
  PointCloud cloud;
  cloud.points = ClusteredPoints(500, rng);
  cloud.normals = cloud.points.colwise().normalized();
  for (int i = 0; i < cloud.size(); ++i) cloud.labels.push_back(i % 7);

  const PointCloud thinned = VoxelThin(cloud, kVoxel);
  const std::vector<int> kept = VoxelThinIndices(cloud.points, kVoxel);

  ASSERT_EQ(thinned.size(), static_cast<int>(kept.size()));
  ASSERT_TRUE(thinned.has_normals());
  ASSERT_TRUE(thinned.has_labels());
  for (int i = 0; i < thinned.size(); ++i) {
    EXPECT_EQ(thinned.points.col(i), cloud.points.col(kept[i]));
    EXPECT_EQ(thinned.normals.col(i), cloud.normals.col(kept[i]));
    EXPECT_EQ(thinned.labels[i], cloud.labels[kept[i]]);
  }
}

TEST(VoxelFilterTest, NonPositiveVoxelOrEmptyInputKeepsEveryPoint) {
  std::mt19937 rng(4);
  const Eigen::Matrix3Xd points = ClusteredPoints(50, rng);

  const std::vector<int> zero = VoxelThinIndices(points, 0.0);

  EXPECT_EQ(zero.size(), 50u);
  EXPECT_EQ(VoxelThinIndices(points, -1.0).size(), 50u);
  EXPECT_TRUE(VoxelThinIndices(Eigen::Matrix3Xd(3, 0), kVoxel).empty());
}

}  // namespace
}  // namespace fitgrasp
