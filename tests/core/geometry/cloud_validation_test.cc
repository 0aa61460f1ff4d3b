#include "core/geometry/cloud_validation.h"

#include <limits>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/status_matchers.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::StatusIs;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// A 0.3 m bin scene half a metre in front of the camera, with unit normals and labels.
PointCloud BinScene(int n = 1000) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> coordinate(-0.15, 0.15);
  PointCloud cloud;
  cloud.points.resize(3, n);
  for (int i = 0; i < n; ++i)
    cloud.points.col(i) << coordinate(rng), coordinate(rng), 0.5 + coordinate(rng);
  cloud.normals = (-cloud.points).colwise().normalized();
  cloud.labels.assign(n, -1);
  return cloud;
}

TEST(CloudValidationTest, AcceptsAPlausibleSceneInMetres) {
  const PointCloud cloud = BinScene();

  const absl::Status status = ValidateSceneCloud(cloud);

  EXPECT_THAT(status, IsOk());
}

TEST(CloudValidationTest, MillimetreCloudIsRejectedWithAMillimetreHint) {
  PointCloud cloud = BinScene();
  cloud.points *= 1000.0;

  const absl::Status status = ValidateSceneCloud(cloud);

  EXPECT_THAT(status, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("millimetres")));
}

TEST(CloudValidationTest, FarAwayJunkIsRejectedWithoutAMillimetreHint) {
  PointCloud cloud = BinScene();
  cloud.points.col(5) << 1e6, 0, 0;

  const absl::Status status = ValidateSceneCloud(cloud);

  EXPECT_THAT(status, StatusIs(absl::StatusCode::kInvalidArgument,
                               AllOf(HasSubstr("exceeds"), Not(HasSubstr("millimetres")))));
}

TEST(CloudValidationTest, NonFinitePointIsNamedByIndex) {
  PointCloud cloud = BinScene();
  cloud.points(1, 123) = std::numeric_limits<double>::quiet_NaN();

  const absl::Status status = ValidateSceneCloud(cloud);

  EXPECT_THAT(status, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("point 123")));
}

TEST(CloudValidationTest, NormalsCountMismatchIsRejected) {
  PointCloud cloud = BinScene();
  cloud.normals.conservativeResize(3, 999);

  const absl::Status status = ValidateSceneCloud(cloud);

  EXPECT_THAT(status, StatusIs(absl::StatusCode::kInvalidArgument,
                               HasSubstr("1000 points but 999 normals")));
}

TEST(CloudValidationTest, NonUnitNormalIsNamedByIndex) {
  PointCloud cloud = BinScene();
  cloud.normals.col(42) *= 2.0;

  const absl::Status status = ValidateSceneCloud(cloud);

  EXPECT_THAT(status, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("normal 42")));
}

TEST(CloudValidationTest, LabelsCountMismatchIsRejected) {
  PointCloud cloud = BinScene();
  cloud.labels.pop_back();

  const absl::Status status = ValidateSceneCloud(cloud);

  EXPECT_THAT(status, StatusIs(absl::StatusCode::kInvalidArgument,
                               HasSubstr("1000 points but 999 labels")));
}

TEST(CloudValidationTest, PointCountOutsideTheLimitsIsRejected) {
  const PointCloud cloud = BinScene(20);

  const absl::Status too_few = ValidateSceneCloud(cloud, {.min_points = 21});

  EXPECT_THAT(too_few, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("20 points")));
  EXPECT_THAT(ValidateSceneCloud(cloud, {.max_points = 19}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("limit is 19")));
  EXPECT_THAT(ValidateSceneCloud(PointCloud{}), StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace fitgrasp
