#include "core/fitting/isf.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::CylinderAlongX;
using testing::DefaultGripper;
using testing::Pose;
using testing::SampleMesh;

constexpr double kPositionTolerance = 0.001;  // m
constexpr double kAngleTolerance = 2.0 * M_PI / 180.0;
constexpr double kWidthTolerance = 0.0005;  // m
constexpr double kGrooveRadius = 0.010;     // The default gripper's groove.

// Pose of the test cylinder (axis = its local x) in the scene frame C.
Eigen::Isometry3d CylinderPose() { return Pose({0.02, -0.01, 0.45}, {0.3, -0.2, 0.5}); }

ScenePyramid CylinderScene(double sigma = 0.0, double drop = 0.0) {
  PointCloud cloud = SampleMesh(CylinderAlongX(kGrooveRadius, 0.08), 0.001, CylinderPose());
  if (sigma > 0.0 || drop > 0.0) cloud = testing::Perturb(cloud, sigma, drop, 11);
  return *ScenePyramid::Build(cloud);
}

// Error of a fit on the cylinder modulo its symmetries (rotation about and sliding along the
// axis): the gripper's x axis must be the cylinder axis and its origin on the axis.
struct CylinderFitError {
  double axis_angle;
  double origin_offset;
};
CylinderFitError ErrorOnCylinder(const Eigen::Isometry3d& X_CG) {
  const Eigen::Isometry3d X_OG = CylinderPose().inverse() * X_CG;
  const Eigen::Vector3d x_O = X_OG.linear().col(0);
  return {std::acos(std::min(1.0, std::abs(x_O.x()))), X_OG.translation().tail<2>().norm()};
}

// Random start within ±5 mm, ±15° of the optimum, at a wrong width.
Eigen::Isometry3d PerturbedStart(std::mt19937& rng) {
  std::uniform_real_distribution<double> offset(-0.005, 0.005);
  std::uniform_real_distribution<double> angle(-15.0 * M_PI / 180.0, 15.0 * M_PI / 180.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(offset(rng), offset(rng), offset(rng)).normalized();
  return CylinderPose() * Pose({offset(rng), offset(rng), offset(rng)}, axis * angle(rng));
}

TEST(IsfTest, RecoversGroovedCylinderFromPerturbedStarts) {
  const ScenePyramid scene = CylinderScene();
  std::mt19937 rng(5);

  for (int trial = 0; trial < 20; ++trial) {
    const double start_width = trial % 2 == 0 ? 0.014 : 0.027;
    const auto result = RunIsf(DefaultGripper(), scene, PerturbedStart(rng), start_width);

    ASSERT_TRUE(result.ok()) << result.status();
    ASSERT_TRUE(result->ok()) << "trial " << trial << ": " << result->reason;
    const CylinderFitError error = ErrorOnCylinder(result->X_CG);
    EXPECT_LT(error.axis_angle, kAngleTolerance) << "trial " << trial;
    EXPECT_LT(error.origin_offset, kPositionTolerance) << "trial " << trial;
    EXPECT_NEAR(result->width, 2.0 * kGrooveRadius, kWidthTolerance) << "trial " << trial;
  }
}

}  // namespace
}  // namespace fitgrasp
