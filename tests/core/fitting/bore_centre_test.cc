#include "core/fitting/bore_centre.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

// The wall of an 18 mm bore about the z axis, 10 mm deep (z in [-5, 5] mm), sampled every 1 mm
// over the angles [a0, a1] and, if given, [b0, b1] (rad), normals toward the axis; and the
// ring's top face at z = -5 mm, 9-13 mm from the axis, normals along -z.
ScenePyramid BoreWall(double a0, double a1, double b0 = 0.0, double b1 = -1.0) {
  const double r = 0.009, step = 0.001;
  std::vector<Eigen::Vector3d> p, n;
  auto arc = [&](double from, double to) {
    for (double a = from; a <= to; a += step / r) {
      for (double z = -0.005; z <= 0.005; z += step) {
        p.emplace_back(r * std::cos(a), r * std::sin(a), z);
        n.emplace_back(-std::cos(a), -std::sin(a), 0.0);
      }
    }
  };
  arc(a0, a1);
  if (b1 > b0) arc(b0, b1);
  for (double rho = 0.0095; rho <= 0.013; rho += step) {
    for (double a = 0.0; a < 2.0 * std::numbers::pi; a += step / rho) {
      p.emplace_back(rho * std::cos(a), rho * std::sin(a), -0.005);
      n.emplace_back(0.0, 0.0, -1.0);
    }
  }
  return *ScenePyramid::Build(testing::CloudFrom(p, n));
}

// Blades standing 1.2 mm off the axis along their chord (x_G), jaw along y, approach along z.
Eigen::Isometry3d OffAxisGrasp(double off_x, double off_y) {
  return testing::Pose(Eigen::Vector3d(off_x, off_y, 0.0), Eigen::Vector3d::Zero());
}

TEST(BoreCentreTest, FindsTheAxisAlongTheBladesChordFromAThirdOfTheWall) {
  const ScenePyramid scene = BoreWall(0.2, 2.3);  // 120° of the wall, as a tilted camera sees.

  const auto centre = BoreCentre(scene, OffAxisGrasp(0.0012, 0.0), 0.0089, -0.004, 0.004);

  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 0.0, 2e-4);
  EXPECT_NEAR(centre->y(), 0.0, 1e-9);
  EXPECT_NEAR(centre->z(), 0.0, 1e-9);
}

TEST(BoreCentreTest, KeepsTheGraspsOwnPositionAlongTheJaw) {
  const ScenePyramid scene = BoreWall(0.0, 2.0 * std::numbers::pi);

  const auto centre = BoreCentre(scene, OffAxisGrasp(0.001, 0.0004), 0.0089, -0.004, 0.004);

  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 0.0, 2e-4);
  EXPECT_NEAR(centre->y(), 0.0004, 1e-9);  // The blades' contact decides y, not the circle.
}

TEST(BoreCentreTest, TwoShortOppositeArcsOrAnotherRadiusGiveNoCentre) {
  // Only where two blades would touch: ±10° about ±y.
  const double half = 10.0 * std::numbers::pi / 180.0, up = 0.5 * std::numbers::pi;
  const ScenePyramid blades = BoreWall(up - half, up + half, -up - half, -up + half);
  const ScenePyramid wall = BoreWall(0.0, 2.0 * std::numbers::pi);

  EXPECT_FALSE(BoreCentre(blades, OffAxisGrasp(0.001, 0.0), 0.0089, -0.004, 0.004).has_value());
  EXPECT_FALSE(BoreCentre(wall, OffAxisGrasp(0.0, 0.0), 0.0075, -0.004, 0.004,
                          {.radial_band = 0.002, .max_radius_error = 0.001})
                   .has_value());  // A 15 mm bore expected, an 18 mm one found.
  EXPECT_FALSE(BoreCentre(wall, OffAxisGrasp(0.0, 0.0), 0.009, 0.006, 0.008).has_value());
}

}  // namespace
}  // namespace fitgrasp
