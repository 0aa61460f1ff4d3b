#include "core/geometry/normal_estimation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/status_matchers.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr double kUnitTolerance = 1e-9;   // The result is normalized in double precision.
constexpr double kPlaneTolerance = 1e-4;  // PCL fits in float: exact plane, tiny error.
// 16 random neighbours on the cap reach about 3.6 mm on a 50 mm sphere, an arc of 4 degrees: a
// lopsided neighbourhood tilts the PCA plane by up to about that, a balanced one hardly at all.
constexpr double kCapAngleTolerance = 5.0 * std::numbers::pi / 180.0;
constexpr double kCapMeanAngleTolerance = 1.0 * std::numbers::pi / 180.0;

// A 30 x 30 grid on the plane z = 0.5 (a camera cloud seen from the origin), 2 mm pitch.
PointCloud PlaneCloud() {
  PointCloud cloud;
  cloud.points.resize(3, 900);
  for (int i = 0; i < 900; ++i) {
    cloud.points.col(i) << 0.002 * (i % 30) - 0.03, 0.002 * (i / 30) - 0.03, 0.5;
  }
  return cloud;
}

constexpr double kSphereRadius = 0.05;
const Eigen::Vector3d kSphereCentre(0.0, 0.0, 0.4);

// The cap of the sphere facing a camera at the origin (within 60 degrees of -z), random points.
PointCloud SphereCapCloud() {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> cos_polar(std::cos(std::numbers::pi / 3), 1.0);
  std::uniform_real_distribution<double> azimuth(0.0, 2.0 * std::numbers::pi);
  PointCloud cloud;
  cloud.points.resize(3, 3000);
  for (int i = 0; i < 3000; ++i) {
    const double c = cos_polar(rng), s = std::sqrt(1.0 - c * c), a = azimuth(rng);
    cloud.points.col(i) =
        kSphereCentre + kSphereRadius * Eigen::Vector3d(s * std::cos(a), s * std::sin(a), -c);
  }
  return cloud;
}

TEST(NormalEstimationTest, PlaneNormalsAreUnitAndFaceTheCamera) {
  const PointCloud plane = PlaneCloud();

  const auto normals = EstimateNormals(plane);

  ASSERT_THAT(normals, IsOk());
  ASSERT_EQ(normals->cols(), plane.size());
  for (int i = 0; i < plane.size(); ++i) {
    EXPECT_NEAR(normals->col(i).norm(), 1.0, kUnitTolerance);
    EXPECT_LT((normals->col(i) - Eigen::Vector3d(0, 0, -1)).norm(), kPlaneTolerance) << i;
  }
}

TEST(NormalEstimationTest, SphereCapNormalsAreRadialAndFaceTheCamera) {
  const PointCloud cap = SphereCapCloud();

  const auto normals = EstimateNormals(cap, {.k_neighbors = 16, .threads = 2});

  ASSERT_THAT(normals, IsOk());
  double angle_sum = 0.0;
  for (int i = 0; i < cap.size(); ++i) {
    const Eigen::Vector3d radial = (cap.points.col(i) - kSphereCentre).normalized();
    const double angle = std::acos(std::min(1.0, normals->col(i).dot(radial)));
    EXPECT_NEAR(normals->col(i).norm(), 1.0, kUnitTolerance);
    EXPECT_LT(angle, kCapAngleTolerance) << "point " << i;
    EXPECT_GT(normals->col(i).dot(-cap.points.col(i)), 0.0) << "point " << i;  // Toward camera.
    angle_sum += angle;
  }
  EXPECT_LT(angle_sum / cap.size(), kCapMeanAngleTolerance);
}

TEST(NormalEstimationTest, ViewpointOptionOverridesTheSensorOrigin) {
  PointCloud plane = PlaneCloud();
  plane.sensor_origin = Eigen::Vector3d(0, 0, 0);

  const auto normals = EstimateNormals(plane, {.viewpoint = Eigen::Vector3d(0, 0, 2)});

  ASSERT_THAT(normals, IsOk());
  for (int i = 0; i < plane.size(); ++i) {
    EXPECT_LT((normals->col(i) - Eigen::Vector3d(0, 0, 1)).norm(), kPlaneTolerance) << i;
  }
}

TEST(NormalEstimationTest, SensorOriginIsTheDefaultViewpoint) {
  PointCloud plane = PlaneCloud();
  plane.sensor_origin = Eigen::Vector3d(0.1, 0.0, 1.0);

  const auto normals = EstimateNormals(plane, {.radius = 0.005});

  ASSERT_THAT(normals, IsOk());
  for (int i = 0; i < plane.size(); ++i) {
    EXPECT_LT((normals->col(i) - Eigen::Vector3d(0, 0, 1)).norm(), kPlaneTolerance) << i;
  }
}

TEST(NormalEstimationTest, RejectsTooFewPointsAndBadOptions) {
  PointCloud two;
  two.points = Eigen::Matrix3Xd::Identity(3, 2);

  const auto too_few = EstimateNormals(two);

  EXPECT_THAT(too_few, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("3 points")));
  EXPECT_THAT(EstimateNormals(PlaneCloud(), {.k_neighbors = 2}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("k_neighbors")));
  EXPECT_THAT(EstimateNormals(PlaneCloud(), {.threads = 0}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("threads")));
}

}  // namespace
}  // namespace fitgrasp
