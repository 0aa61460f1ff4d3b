#include "core/fitting/isf.h"

#include <cmath>
#include <random>

#include <gmock/gmock.h>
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
constexpr double kWidthTolerance = 0.0005;      // m
constexpr double kNoisyWidthTolerance = 0.001;  // m: the σ of the noise test.
constexpr double kGrooveRadius = 0.010;         // The default gripper's groove.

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

TEST(IsfTest, FlatPadsOnSlabCloseToItsThickness) {
  const GripperModel pads = testing::FlatPadGripper(0.010, 0.030, 0.024);

  for (const double thickness : {0.012, 0.020, 0.028}) {
    const ScenePyramid scene = *ScenePyramid::Build(testing::SlabFaces(thickness, 0.06, 0.001));
    const auto result = RunIsf(pads, scene, Pose({0.001, 0.0, 0.002}, {0.0, 0.05, 0.08}), 0.024);

    ASSERT_TRUE(result.ok()) << result.status();
    ASSERT_TRUE(result->ok()) << result->reason;
    EXPECT_NEAR(result->width, thickness, 0.0002) << "slab " << thickness;
    EXPECT_FALSE(result->width_at_limit);
  }
}

TEST(IsfTest, SlabOutsideWidthRangeClampsAndReportsIt) {
  const GripperModel pads = testing::FlatPadGripper(0.010, 0.030, 0.020);

  for (const auto& [thickness, limit] : {std::pair{0.036, 0.030}, std::pair{0.006, 0.010}}) {
    const ScenePyramid scene = *ScenePyramid::Build(testing::SlabFaces(thickness, 0.06, 0.001));
    const auto result = RunIsf(pads, scene, Eigen::Isometry3d::Identity(), 0.020);

    ASSERT_TRUE(result.ok()) << result.status();
    EXPECT_DOUBLE_EQ(result->width, limit) << "slab " << thickness;
    EXPECT_TRUE(result->width_at_limit);
    EXPECT_THAT(result->reason, ::testing::HasSubstr("width clamped"));
  }
}

// The same cylinder and start, seen from a second frame D.
struct TwoFrames {
  PointCloud in_C;
  PointCloud in_D;
  Eigen::Isometry3d X_DC;
  Eigen::Isometry3d start_C;
};
TwoFrames CylinderInTwoFrames() {
  TwoFrames f;
  f.in_C = SampleMesh(CylinderAlongX(kGrooveRadius, 0.08), 0.001, CylinderPose());
  f.X_DC = Pose({0.3, -0.7, 0.2}, {1.0, 2.0, -0.5});
  f.in_D = f.in_C;
  f.in_D.points = (f.X_DC.linear() * f.in_C.points).colwise() + f.X_DC.translation();
  f.in_D.normals = f.X_DC.linear() * f.in_C.normals;
  f.start_C = CylinderPose() * Pose({0.002, -0.003, 0.001}, {0.1, 0.0, -0.1});
  return f;
}

TEST(IsfTest, ResultMovesRigidlyWithSceneAndStart) {
  const TwoFrames f = CylinderInTwoFrames();
  const ScenePyramidOptions unthinned{.thin_coarse_levels = false};

  const auto in_C =
      RunIsf(DefaultGripper(), *ScenePyramid::Build(f.in_C, unthinned), f.start_C, 0.025);
  const auto in_D =
      RunIsf(DefaultGripper(), *ScenePyramid::Build(f.in_D, unthinned), f.X_DC * f.start_C, 0.025);

  ASSERT_TRUE(in_C.ok() && in_D.ok());
  const Eigen::Isometry3d diff = (f.X_DC * in_C->X_CG).inverse() * in_D->X_CG;
  EXPECT_LT(diff.translation().norm(), 1e-5);  // Float k-d tree: exact up to rounding.
  EXPECT_LT(Eigen::AngleAxisd(diff.linear()).angle(), 1e-4);
  EXPECT_NEAR(in_C->width, in_D->width, 1e-6);
}

TEST(IsfTest, VoxelThinnedPyramidKeepsTheOptimumWhenTheSceneMoves) {
  const TwoFrames f = CylinderInTwoFrames();

  const auto in_C = RunIsf(DefaultGripper(), *ScenePyramid::Build(f.in_C), f.start_C, 0.025);
  const auto in_D =
      RunIsf(DefaultGripper(), *ScenePyramid::Build(f.in_D), f.X_DC * f.start_C, 0.025);

  // Coarse levels are thinned on an axis-aligned grid, so the path differs; the optimum (modulo
  // the cylinder's rotation about and sliding along its axis) does not.
  ASSERT_TRUE(in_C.ok() && in_D.ok());
  const CylinderFitError error_C = ErrorOnCylinder(in_C->X_CG);
  const CylinderFitError error_D = ErrorOnCylinder(f.X_DC.inverse() * in_D->X_CG);
  EXPECT_LT(std::abs(error_C.origin_offset - error_D.origin_offset), 1e-4);
  EXPECT_LT(std::abs(error_C.axis_angle - error_D.axis_angle), 1e-3);
  EXPECT_NEAR(in_C->width, in_D->width, 1e-4);
}

TEST(IsfTest, ToleratesMillimetreNoiseAndMissingPoints) {
  const ScenePyramid scene = CylinderScene(/*sigma=*/0.001, /*drop=*/0.3);
  std::mt19937 rng(17);

  for (int trial = 0; trial < 10; ++trial) {
    const auto result = RunIsf(DefaultGripper(), scene, PerturbedStart(rng), 0.027);

    ASSERT_TRUE(result.ok()) << result.status();
    ASSERT_TRUE(result->ok()) << "trial " << trial << ": " << result->reason;
    const CylinderFitError error = ErrorOnCylinder(result->X_CG);
    EXPECT_LT(error.axis_angle, kAngleTolerance) << "trial " << trial;
    EXPECT_LT(error.origin_offset, kPositionTolerance) << "trial " << trial;
    EXPECT_NEAR(result->width, 2.0 * kGrooveRadius, kNoisyWidthTolerance) << "trial " << trial;
  }
}

TEST(IsfTest, IterationsStayWithinEachLevelsLimit) {
  const ScenePyramid scene = CylinderScene(0.001, 0.0);
  std::mt19937 rng(23);

  for (const int max_iterations : {200, 16, 3}) {
    const IsfOptions options{.max_iterations = max_iterations};
    const auto result = RunIsf(DefaultGripper(), scene, PerturbedStart(rng), 0.014, options);

    ASSERT_TRUE(result.ok()) << result.status();
    ASSERT_EQ(result->iterations_per_level.size(), 4u);
    for (int l = 0; l < 4; ++l) {
      EXPECT_LE(result->iterations_per_level[l], std::max(1, max_iterations >> l)) << "level " << l;
      EXPECT_GE(result->iterations_per_level[l], 1) << "level " << l;
    }
  }
}

TEST(IsfTest, StartFarFromAnySurfaceIsAnOutcomeNotAnError) {
  const ScenePyramid scene = CylinderScene();

  const auto result = RunIsf(DefaultGripper(), scene, Pose({3.0, 3.0, 3.0}, {0, 0, 0}), 0.02);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_FALSE(result->ok());
  EXPECT_NE(result->outcome, IsfOutcome::kConverged);
  EXPECT_FALSE(result->reason.empty());
}

TEST(IsfTest, RejectsBadOptionsWithTheFieldName) {
  const ScenePyramid scene = CylinderScene();

  const auto levels = RunIsf(DefaultGripper(), scene, CylinderPose(), 0.02, {.levels = 0});
  const auto tolerance = RunIsf(DefaultGripper(), scene, CylinderPose(), 0.02, {.tolerance = 2.0});

  EXPECT_EQ(levels.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(levels.status().message()), ::testing::HasSubstr("isf.levels"));
  EXPECT_THAT(std::string(tolerance.status().message()), ::testing::HasSubstr("isf.tolerance"));
}

}  // namespace
}  // namespace fitgrasp
