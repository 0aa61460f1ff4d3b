#include "core/fitting/free_translation.h"

#include <gtest/gtest.h>

#include "tests/core/fitting/random_pairs.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::Pose;

constexpr double kAxisTolerance = 0.02;  // |sin| of the angle to the expected direction.

TEST(FreeTranslationTest, GrooveOnACylinderSlidesAlongTheCylinderAxisOnly) {
  const Eigen::Isometry3d X_CO = Pose({0.01, 0.02, 0.5}, {0.3, 0.2, -0.1});
  const ScenePyramid scene =
      *ScenePyramid::Build(testing::SampleMesh(testing::CylinderAlongX(0.010, 0.08), 0.001, X_CO));

  const std::vector<Eigen::Vector3d> free =
      FindFreeTranslations(Level0Pairs(testing::DefaultGripper(), scene, X_CO, 0.020), 0.05);

  ASSERT_EQ(free.size(), 1u);
  EXPECT_LT(free[0].cross(X_CO.linear().col(0)).norm(), kAxisTolerance);
}

TEST(FreeTranslationTest, FlatPadsOnASlabSlideInItsPlane) {
  const GripperModel pads = testing::FlatPadGripper(0.010, 0.030, 0.020);
  const ScenePyramid scene = *ScenePyramid::Build(testing::SlabFaces(0.020, 0.06, 0.001));

  const std::vector<Eigen::Vector3d> free =
      FindFreeTranslations(Level0Pairs(pads, scene, Eigen::Isometry3d::Identity(), 0.020), 0.05);

  ASSERT_EQ(free.size(), 2u);
  for (const Eigen::Vector3d& d : free) EXPECT_LT(std::abs(d.y()), kAxisTolerance);  // ⟂ jaw.
}

TEST(FreeTranslationTest, PairsWithNormalsInAllDirectionsHaveNoFreeTranslation) {
  const Correspondences c = testing::PairsWithRandomNormals();

  EXPECT_TRUE(FindFreeTranslations(c, 0.05).empty());
  EXPECT_TRUE(FindFreeTranslations(Correspondences{}, 0.05).empty());  // No pairs.
}

TEST(FreeTranslationTest, SlidFitsKeepTheirErrorOnTheShaftAndLoseContactPastItsEnd) {
  // An 80 mm shaft along x; the default gripper's 20 mm-wide fingers at its middle.
  const Eigen::Isometry3d X_CO = Pose({0.0, 0.0, 0.5}, {0, 0, 0});
  const ScenePyramid scene =
      *ScenePyramid::Build(testing::SampleMesh(testing::CylinderAlongX(0.010, 0.08), 0.001, X_CO));
  const GripperModel& gripper = testing::DefaultGripper();
  const IsfResult fit = RescoreMovedFit(gripper, scene, IsfResult{}, X_CO, 0.020);
  ASSERT_TRUE(fit.ok());
  const std::vector<Eigen::Vector3d> free = FreeTranslationsOfFit(gripper, scene, fit);
  ASSERT_EQ(free.size(), 1u);

  const std::vector<SlidFit> slid =
      SlideFit(gripper, scene, fit, {0.012 * free[0], -0.024 * free[0], 0.045 * free[0]});

  // ±12 and ±24 mm keep the fingers on the shaft: same error and coverage. At 45 mm the fingers
  // (x within ±10 mm of the grasp) hang 15 mm past the end: a 5 mm strip of contact.
  ASSERT_EQ(slid.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(slid[i].fit.fit_error, fit.fit_error, 1e-8);  // m²; the score halves at 1e-6.
    EXPECT_NEAR(slid[i].fit.coverage, fit.coverage, 0.05);
    EXPECT_NEAR((slid[i].fit.X_CG.translation() - fit.X_CG.translation()).norm(),
                slid[i].offset.norm(), 1e-12);
  }
  EXPECT_LT(slid[2].fit.coverage, 0.5 * fit.coverage);
}

}  // namespace
}  // namespace fitgrasp
