#include "core/geometry/cloud_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/geometry/scoped_temp_dir.h"
#include "tests/testing/status_matchers.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::ScopedTempDir;
using ::fitgrasp::testing::StatusIs;
using ::testing::HasSubstr;

// PCD stores float32: coordinates below 1 m round-trip within one float ulp (6e-8 m) and more.
constexpr double kFloatTolerance = 1e-6;

// An organized width x height cloud with unit normals and labels (including -1), seen from a
// sensor at `origin`.
PointCloud OrganizedCloud(int width, int height, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-0.2, 0.2);
  std::uniform_int_distribution<int> label(-1, 5);
  PointCloud cloud;
  const int n = width * height;
  cloud.points.resize(3, n);
  cloud.normals.resize(3, n);
  for (int i = 0; i < n; ++i) {
    cloud.points.col(i) << coordinate(rng), coordinate(rng), 0.5 + coordinate(rng);
    cloud.normals.col(i) = Eigen::Vector3d(coordinate(rng), coordinate(rng), -1.0).normalized();
    cloud.labels.push_back(i == 0 ? -1 : label(rng));
  }
  cloud.sensor_origin = Eigen::Vector3d(0.01, -0.02, 0.03);
  cloud.width = width;
  cloud.height = height;
  return cloud;
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CloudIoTest, PcdRoundTripKeepsPointsNormalsLabelsAndSensorOrigin) {
  const ScopedTempDir dir;
  const PointCloud cloud = OrganizedCloud(8, 6, 1);

  ASSERT_THAT(SavePointCloudPcd(dir.File("scene.pcd"), cloud), IsOk());
  const auto loaded = LoadPointCloud(dir.File("scene.pcd"));

  ASSERT_THAT(loaded, IsOk());
  ASSERT_EQ(loaded->size(), cloud.size());
  EXPECT_TRUE(loaded->points.isApprox(cloud.points, kFloatTolerance));
  ASSERT_TRUE(loaded->has_normals());
  EXPECT_TRUE(loaded->normals.isApprox(cloud.normals, kFloatTolerance));
  EXPECT_EQ(loaded->labels, cloud.labels);
  ASSERT_TRUE(loaded->sensor_origin.has_value());
  EXPECT_LT((*loaded->sensor_origin - *cloud.sensor_origin).norm(), kFloatTolerance);
  EXPECT_EQ(loaded->width, 8);
  EXPECT_EQ(loaded->height, 6);
}

TEST(CloudIoTest, PcdWithoutNormalsLabelsOrOriginLoadsWithoutThem) {
  const ScopedTempDir dir;
  PointCloud cloud = OrganizedCloud(10, 1, 2);
  cloud.normals.resize(3, 0);
  cloud.labels.clear();
  cloud.sensor_origin.reset();

  ASSERT_THAT(SavePointCloudPcd(dir.File("plain.pcd"), cloud), IsOk());
  const auto loaded = LoadPointCloud(dir.File("plain.pcd"));

  ASSERT_THAT(loaded, IsOk());
  EXPECT_TRUE(loaded->points.isApprox(cloud.points, kFloatTolerance));
  EXPECT_FALSE(loaded->has_normals());
  EXPECT_FALSE(loaded->has_labels());
  EXPECT_FALSE(loaded->sensor_origin.has_value());
}

TEST(CloudIoTest, UnitScaleScalesPointsAndSensorOriginButNotNormals) {
  const ScopedTempDir dir;
  const PointCloud cloud = OrganizedCloud(4, 4, 3);
  ASSERT_THAT(SavePointCloudPcd(dir.File("mm.pcd"), cloud), IsOk());

  const auto loaded = LoadPointCloud(dir.File("mm.pcd"), {.unit_scale = 0.001});

  ASSERT_THAT(loaded, IsOk());
  EXPECT_TRUE(loaded->points.isApprox(0.001 * cloud.points, kFloatTolerance));
  EXPECT_TRUE(loaded->normals.isApprox(cloud.normals, kFloatTolerance));
  EXPECT_LT((*loaded->sensor_origin - 0.001 * *cloud.sensor_origin).norm(), kFloatTolerance);
}

TEST(CloudIoTest, NonFinitePointsAreDroppedAndTheCloudBecomesUnorganized) {
  const ScopedTempDir dir;
  PointCloud cloud = OrganizedCloud(5, 4, 4);
  cloud.points.col(3).setConstant(std::numeric_limits<double>::quiet_NaN());
  cloud.points(2, 7) = std::numeric_limits<double>::quiet_NaN();
  ASSERT_THAT(SavePointCloudPcd(dir.File("holes.pcd"), cloud), IsOk());

  const auto loaded = LoadPointCloud(dir.File("holes.pcd"));

  ASSERT_THAT(loaded, IsOk());
  ASSERT_EQ(loaded->size(), 18);
  EXPECT_TRUE(loaded->points.allFinite());
  EXPECT_EQ(loaded->height, 1);
  EXPECT_EQ(loaded->labels[3], cloud.labels[4]);  // Labels follow their points.
  EXPECT_TRUE(loaded->points.col(6).isApprox(cloud.points.col(8), kFloatTolerance));
}

TEST(CloudIoTest, NonFinitePointsAreAnErrorWhenNotDropped) {
  const ScopedTempDir dir;
  PointCloud cloud = OrganizedCloud(5, 4, 5);
  cloud.points.col(3).setConstant(std::numeric_limits<double>::quiet_NaN());
  ASSERT_THAT(SavePointCloudPcd(dir.File("holes.pcd"), cloud), IsOk());

  const auto loaded = LoadPointCloud(dir.File("holes.pcd"), {.drop_non_finite = false});

  EXPECT_THAT(loaded,
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(dir.File("holes.pcd"))));
  EXPECT_THAT(loaded, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("1 non-finite")));
}

TEST(CloudIoTest, CloudWithoutAnyFinitePointIsRejected) {
  const ScopedTempDir dir;
  PointCloud cloud = OrganizedCloud(3, 1, 6);
  cloud.points.setConstant(std::numeric_limits<double>::infinity());
  ASSERT_THAT(SavePointCloudPcd(dir.File("void.pcd"), cloud), IsOk());

  const auto loaded = LoadPointCloud(dir.File("void.pcd"));

  EXPECT_THAT(loaded, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("no finite point")));
}

TEST(CloudIoTest, ReadsAsciiPly) {
  const ScopedTempDir dir;
  WriteText(dir.File("tri.ply"),
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n0 0 0.5\n0.1 0 0.5\n0 0.2 0.5\n");

  const auto loaded = LoadPointCloud(dir.File("tri.ply"));

  ASSERT_THAT(loaded, IsOk());
  ASSERT_EQ(loaded->size(), 3);
  EXPECT_TRUE(loaded->points.col(1).isApprox(Eigen::Vector3d(0.1, 0, 0.5), kFloatTolerance));
  EXPECT_TRUE(loaded->points.col(2).isApprox(Eigen::Vector3d(0, 0.2, 0.5), kFloatTolerance));
  EXPECT_FALSE(loaded->has_normals());
}

TEST(CloudIoTest, MissingFileIsNotFound) {
  const ScopedTempDir dir;

  const auto loaded = LoadPointCloud(dir.File("absent.pcd"));

  EXPECT_THAT(loaded, StatusIs(absl::StatusCode::kNotFound, HasSubstr(dir.File("absent.pcd"))));
}

TEST(CloudIoTest, UnknownExtensionIsInvalidArgument) {
  const ScopedTempDir dir;
  WriteText(dir.File("cloud.xyz"), "0 0 0\n1 1 1\n");

  const auto loaded = LoadPointCloud(dir.File("cloud.xyz"));

  EXPECT_THAT(loaded, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(".xyz")));
}

TEST(CloudIoTest, GarbageContentIsInvalidArgumentNamingTheFile) {
  const ScopedTempDir dir;
  WriteText(dir.File("junk.pcd"), "this is not a point cloud\n\x01\x02\x03 garbage\n");
  WriteText(dir.File("junk.ply"), "ply\nthis is not a ply header\n");

  const auto pcd = LoadPointCloud(dir.File("junk.pcd"));
  const auto ply = LoadPointCloud(dir.File("junk.ply"));

  EXPECT_THAT(pcd, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(dir.File("junk.pcd"))));
  EXPECT_THAT(ply, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(dir.File("junk.ply"))));
}

TEST(CloudIoTest, PcdHeaderWithoutDataOrFieldsIsInvalidArgument) {
  const ScopedTempDir dir;
  WriteText(dir.File("no_data.pcd"),
            "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\n"
            "HEIGHT 1\nPOINTS 1\n0 0 0\n");
  WriteText(dir.File("no_fields.pcd"), "VERSION .7\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n");

  const auto no_data = LoadPointCloud(dir.File("no_data.pcd"));
  const auto no_fields = LoadPointCloud(dir.File("no_fields.pcd"));

  EXPECT_THAT(no_data, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("no_data.pcd")));
  EXPECT_THAT(no_fields, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("no_fields.pcd")));
}

TEST(CloudIoTest, TruncatedBinaryPcdIsInvalidArgument) {
  const ScopedTempDir dir;
  ASSERT_THAT(SavePointCloudPcd(dir.File("full.pcd"), OrganizedCloud(40, 30, 9)), IsOk());
  std::filesystem::copy_file(dir.File("full.pcd"), dir.File("cut.pcd"));
  std::filesystem::resize_file(dir.File("cut.pcd"),
                               std::filesystem::file_size(dir.File("cut.pcd")) / 2);

  const auto loaded = LoadPointCloud(dir.File("cut.pcd"));

  EXPECT_THAT(loaded, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("cut.pcd")));
}

TEST(CloudIoTest, NonPositiveUnitScaleIsInvalidArgument) {
  const ScopedTempDir dir;
  ASSERT_THAT(SavePointCloudPcd(dir.File("ok.pcd"), OrganizedCloud(2, 2, 7)), IsOk());

  const auto zero = LoadPointCloud(dir.File("ok.pcd"), {.unit_scale = 0.0});

  EXPECT_THAT(zero, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("unit_scale")));
  EXPECT_THAT(LoadPointCloud(dir.File("ok.pcd"), {.unit_scale = -1.0}),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(LoadPointCloud(dir.File("ok.pcd"), {.unit_scale = NAN}),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(CloudIoTest, SaveToEmptyPathOrMissingFolderFails) {
  const ScopedTempDir dir;
  const PointCloud cloud = OrganizedCloud(2, 2, 8);

  const absl::Status empty = SavePointCloudPcd("", cloud);

  EXPECT_THAT(empty, StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(SavePointCloudPcd(dir.File("no/such/folder/cloud.pcd"), cloud),
              StatusIs(absl::StatusCode::kInternal));
}

}  // namespace
}  // namespace fitgrasp
