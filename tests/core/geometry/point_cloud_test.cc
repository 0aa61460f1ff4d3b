#include "core/geometry/point_cloud.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Five points along x (x = 0..4), normals +z, labels 10..14, organized 5 x 1.
PointCloud FivePoints() {
  PointCloud cloud;
  cloud.points.resize(3, 5);
  cloud.normals.resize(3, 5);
  for (int i = 0; i < 5; ++i) {
    cloud.points.col(i) << i, 0.5 * i, -i;
    cloud.normals.col(i) = Eigen::Vector3d::UnitZ();
    cloud.labels.push_back(10 + i);
  }
  cloud.sensor_origin = Eigen::Vector3d(1, 2, 3);
  cloud.frame_id = "camera_left";
  cloud.width = 5;
  cloud.height = 1;
  return cloud;
}

TEST(PointCloudTest, BoundingBoxSpansThePoints) {
  const PointCloud cloud = FivePoints();

  const AlignedBox box = BoundingBox(cloud.points);

  EXPECT_EQ(box.min, Eigen::Vector3d(0, 0, -4));
  EXPECT_EQ(box.max, Eigen::Vector3d(4, 2, 0));
  EXPECT_EQ(box.Extent(), Eigen::Vector3d(4, 2, 4));
  EXPECT_EQ(box.Center(), Eigen::Vector3d(2, 1, -2));
  EXPECT_TRUE(box.Contains(Eigen::Vector3d(4, 2, 0)));  // Inclusive.
  EXPECT_FALSE(box.Contains(Eigen::Vector3d(4.1, 1, -1)));
  EXPECT_FALSE(box.IsEmpty());
}

TEST(PointCloudTest, BoundingBoxOfNothingIsEmpty) {
  const AlignedBox box = BoundingBox(Eigen::Matrix3Xd(3, 0));

  EXPECT_TRUE(box.IsEmpty());
  EXPECT_FALSE(box.Contains(Eigen::Vector3d::Zero()));
}

TEST(PointCloudTest, SelectPointsKeepsOrderAndCarriesNormalsLabelsAndFrame) {
  const PointCloud cloud = FivePoints();

  const PointCloud picked = SelectPoints(cloud, {4, 1, 1});

  ASSERT_EQ(picked.size(), 3);
  EXPECT_EQ(picked.points.col(0), cloud.points.col(4));
  EXPECT_EQ(picked.points.col(2), cloud.points.col(1));
  EXPECT_TRUE(picked.has_normals());
  EXPECT_EQ(picked.labels, (std::vector<int32_t>{14, 11, 11}));
  EXPECT_EQ(picked.frame_id, "camera_left");
  EXPECT_EQ(picked.sensor_origin, cloud.sensor_origin);
  EXPECT_EQ(picked.height, 1);
}

TEST(PointCloudTest, RemoveNonFiniteDropsBadPointsAndCountsThem) {
  PointCloud cloud = FivePoints();
  cloud.points(0, 1) = kNaN;
  cloud.points(2, 3) = kInf;
  int dropped = 0;

  const PointCloud finite = RemoveNonFinite(cloud, &dropped);

  EXPECT_EQ(dropped, 2);
  ASSERT_EQ(finite.size(), 3);
  EXPECT_TRUE(finite.points.allFinite());
  EXPECT_EQ(finite.labels, (std::vector<int32_t>{10, 12, 14}));
  EXPECT_TRUE(finite.has_normals());
}

TEST(PointCloudTest, RemoveNonFiniteDropsAllNormalsWhenAKeptNormalIsBad) {
  PointCloud cloud = FivePoints();
  cloud.normals(0, 2) = kNaN;

  const PointCloud finite = RemoveNonFinite(cloud);

  EXPECT_EQ(finite.size(), 5);
  EXPECT_FALSE(finite.has_normals());
  EXPECT_EQ(finite.normals.cols(), 0);
  EXPECT_TRUE(finite.has_labels());
}

TEST(PointCloudTest, CropToBoxKeepsPointsInsideInclusive) {
  const PointCloud cloud = FivePoints();
  const AlignedBox box{.min = Eigen::Vector3d(1, -1, -3), .max = Eigen::Vector3d(3, 1.5, 0)};

  const PointCloud cropped = CropToBox(cloud, box);

  EXPECT_EQ(cropped.labels, (std::vector<int32_t>{11, 12, 13}));
  EXPECT_TRUE(cropped.has_normals());
}

TEST(PointCloudTest, SizeAccessorsFollowTheColumns) {
  PointCloud cloud = FivePoints();

  cloud.labels.pop_back();

  EXPECT_EQ(cloud.size(), 5);
  EXPECT_FALSE(cloud.empty());
  EXPECT_TRUE(cloud.has_normals());
  EXPECT_FALSE(cloud.has_labels());
  EXPECT_TRUE(PointCloud{}.empty());
  EXPECT_FALSE(PointCloud{}.has_normals());
}

}  // namespace
}  // namespace fitgrasp
