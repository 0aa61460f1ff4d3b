#include "core/fitting/shaft_axis.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// The upper half of a 20 mm shaft along x (as a camera above it sees it), x in [-40, 40] mm,
// sampled every 1 mm, normals outward; with `step`, a 28 mm collar for x > 15 mm.
ScenePyramid UpperHalfOfShaft(bool step = false) {
  const double step_size = 0.001;
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -0.040; x <= 0.040; x += step_size) {
    const double r = step && x > 0.015 ? 0.014 : 0.010;
    for (double a = 0.0; a <= std::numbers::pi; a += step_size / r) {
      p.emplace_back(x, r * std::cos(a), r * std::sin(a));
      n.emplace_back(0.0, std::cos(a), std::sin(a));
    }
  }
  return *ScenePyramid::Build(testing::CloudFrom(p, n));
}

// A groove's free rotation pitched by `pitch` (about y) from the shaft's axis, through a point
// on the axis.
FreeRotation PitchedFreeAxis(double pitch) {
  return {.axis = Eigen::Vector3d(std::cos(pitch), 0.0, std::sin(pitch)),
          .point = Eigen::Vector3d::Zero()};
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

TEST(ShaftAxisTest, FindsTheAxisOfAShaftAGrooveHoldsPitched) {
  const ScenePyramid scene = UpperHalfOfShaft();

  const auto axis = ShaftAxis(scene, PitchedFreeAxis(4.5 * kDegree));

  ASSERT_TRUE(axis.has_value());
  EXPECT_LT(AngleBetween(*axis, Eigen::Vector3d::UnitX()), 0.3 * kDegree);
  EXPECT_GT(axis->x(), 0.0);  // Signed like the free axis.
}

TEST(ShaftAxisTest, IgnoresACollarBesideTheGroove) {
  const ScenePyramid scene = UpperHalfOfShaft(/*step=*/true);

  const auto axis = ShaftAxis(scene, PitchedFreeAxis(-3.0 * kDegree));

  ASSERT_TRUE(axis.has_value());
  EXPECT_LT(AngleBetween(*axis, Eigen::Vector3d::UnitX()), 0.5 * kDegree);
}

TEST(ShaftAxisTest, BelievesNoTurnLargerThanTheLimit) {
  const ScenePyramid scene = UpperHalfOfShaft();

  EXPECT_FALSE(ShaftAxis(scene, PitchedFreeAxis(25.0 * kDegree)).has_value());
}

TEST(ShaftAxisTest, APatchWithoutALongDirectionGivesNoAxis) {
  // A 10 x 10 mm patch of a sphere's top: no direction stands out.
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -0.005; x <= 0.005; x += 0.0005) {
    for (double y = -0.005; y <= 0.005; y += 0.0005) {
      const Eigen::Vector3d q(x, y, std::sqrt(0.02 * 0.02 - x * x - y * y) - 0.01);
      p.push_back(q);
      n.push_back((q - Eigen::Vector3d(0, 0, -0.01)).normalized());
    }
  }
  const ScenePyramid scene = *ScenePyramid::Build(testing::CloudFrom(p, n));

  EXPECT_FALSE(ShaftAxis(scene, PitchedFreeAxis(2.0 * kDegree)).has_value());
}

}  // namespace
}  // namespace fitgrasp
