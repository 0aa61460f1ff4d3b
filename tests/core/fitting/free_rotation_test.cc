#include "core/fitting/free_rotation.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/core/fitting/random_pairs.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::Pose;

constexpr double kAxisTolerance = 0.02;  // |sin| of the angle to the expected axis.

TEST(FreeRotationTest, GrooveOnACylinderTurnsFreelyAboutTheCylinderAxis) {
  const Eigen::Isometry3d X_CO = Pose({0.01, 0.02, 0.5}, {0.3, 0.2, -0.1});
  const ScenePyramid scene =
      *ScenePyramid::Build(testing::SampleMesh(testing::CylinderAlongX(0.010, 0.08), 0.001, X_CO));

  const auto free = FindFreeRotation(Level0Pairs(testing::DefaultGripper(), scene, X_CO, 0.020));

  ASSERT_TRUE(free.has_value());
  const Eigen::Vector3d axis_C = X_CO.linear().col(0);
  EXPECT_LT(free->axis.cross(axis_C).norm(), kAxisTolerance);
  const Eigen::Vector3d offset = free->point - X_CO.translation();
  EXPECT_LT((offset - offset.dot(axis_C) * axis_C).norm(), 5e-4);  // On the axis line.
}

TEST(FreeRotationTest, FlatPadsOnASlabTurnFreelyAboutTheSlabNormal) {
  const GripperModel pads = testing::FlatPadGripper(0.010, 0.030, 0.020);
  const ScenePyramid scene = *ScenePyramid::Build(testing::SlabFaces(0.020, 0.06, 0.001));

  const auto free =
      FindFreeRotation(Level0Pairs(pads, scene, Eigen::Isometry3d::Identity(), 0.020));

  ASSERT_TRUE(free.has_value());
  EXPECT_LT(free->axis.cross(Eigen::Vector3d::UnitY()).norm(), kAxisTolerance);
}

TEST(FreeRotationTest, PairsWithNormalsInAllDirectionsHaveNoFreeRotation) {
  const Correspondences c = testing::PairsWithRandomNormals();

  EXPECT_FALSE(FindFreeRotation(c).has_value());
}

TEST(FreeRotationTest, AlignmentTurnsATiltedCylinderFitUpright) {
  const Eigen::Isometry3d X_CO =
      Pose({0.0, 0.0, 0.49}, {0, 0, 0});  // Shaft along x, below the camera.
  const ScenePyramid scene =
      *ScenePyramid::Build(testing::SampleMesh(testing::CylinderAlongX(0.010, 0.08), 0.001, X_CO));
  const auto tilted =
      RunIsf(testing::DefaultGripper(), scene, X_CO * Pose({0, 0, 0}, {0.4, 0, 0}), 0.02);
  ASSERT_TRUE(tilted.ok() && tilted->ok());
  ASSERT_LT(tilted->X_CG.linear().col(2).z(), std::cos(10.0 * M_PI / 180.0));  // Still tilted.

  const auto aligned =
      AlignFreeRotation(testing::DefaultGripper(), scene, *tilted, Eigen::Vector3d::UnitZ());

  ASSERT_TRUE(aligned.ok()) << aligned.status();
  EXPECT_GT(aligned->X_CG.linear().col(2).z(), std::cos(2.0 * M_PI / 180.0));
  // Still near-perfect: within the growth factor or the slack (here 9e-9 → 1.6e-8 m²).
  const FreeRotationOptions o;
  EXPECT_LE(aligned->fit_error,
            std::max(o.max_error_growth * tilted->fit_error, tilted->fit_error + o.error_slack));
  EXPECT_NEAR(aligned->width, tilted->width, 1e-4);
}

TEST(FreeRotationTest, FamilyMembersTiltTheApproachByTheirAngleAndKeepTheFit) {
  const Eigen::Isometry3d X_CO = Pose({0.0, 0.0, 0.49}, {0, 0, 0});  // Shaft along x.
  const ScenePyramid scene =
      *ScenePyramid::Build(testing::SampleMesh(testing::CylinderAlongX(0.010, 0.08), 0.001, X_CO));
  const auto fit =
      RunIsf(testing::DefaultGripper(), scene, X_CO * Pose({0, 0, 0}, {0.4, 0, 0}), 0.02);
  ASSERT_TRUE(fit.ok() && fit->ok());
  const double step = 20.0 * M_PI / 180.0;

  const std::optional<FreeRotation> free =
      FreeRotationOfFit(testing::DefaultGripper(), scene, *fit);
  ASSERT_TRUE(free.has_value());
  EXPECT_GT(std::abs(free->axis.x()), 0.99);  // The shaft's axis.

  const auto family = TurnAboutFreeRotation(testing::DefaultGripper(), scene, *fit, *free,
                                            Eigen::Vector3d::UnitZ(), {0.0, step, -step});

  ASSERT_TRUE(family.ok()) << family.status();
  ASSERT_EQ(family->size(), 3u);
  const FreeRotationOptions o;
  for (const FreeRotationMember& m : *family) {
    const Eigen::Vector3d z = m.fit.X_CG.linear().col(2);
    EXPECT_NEAR(std::acos(std::min(1.0, z.z())), std::abs(m.tilt), 2.0 * M_PI / 180.0)
        << "tilt " << m.tilt;
    EXPECT_LE(m.fit.fit_error,
              std::max(o.max_error_growth * fit->fit_error, fit->fit_error + o.error_slack));
    EXPECT_NEAR(m.fit.width, fit->width, 1e-4);
    EXPECT_NEAR(m.fit.X_CG.translation().z(), 0.49, 1e-3);  // Still about the shaft's axis.
  }
  // ±20° about the shaft (x) lean the approach to opposite sides.
  EXPECT_LT((*family)[1].fit.X_CG.linear()(1, 2) * (*family)[2].fit.X_CG.linear()(1, 2), 0.0);
}

}  // namespace
}  // namespace fitgrasp
