#include "core/fitting/squeeze_angle.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Pairs on two patches 20 mm apart along y (finger −y at y = −10 mm, finger +y at +10 mm), four
// points each, the object normals there pointing out of the part (toward the finger) and tilted
// `tilt_down` below horizontal: pads on a round part lying on its side, below (> 0) or above
// (< 0) its equator.
Correspondences TwoPatches(double tilt_down, int points_per_finger = 4) {
  const int m = 2 * points_per_finger;
  Correspondences pairs;
  pairs.q.resize(3, m);
  pairs.n_q.resize(3, m);
  pairs.side.resize(m);
  for (int i = 0; i < m; ++i) {
    const int k = i % points_per_finger;
    const double s = i < points_per_finger ? -1.0 : 1.0;
    pairs.q.col(i) = Eigen::Vector3d(0.002 * k, s * 0.010, 0.001 * k);
    pairs.n_q.col(i) = Eigen::Vector3d(0.0, s * std::cos(tilt_down), -std::sin(tilt_down));
    pairs.side[i] = s;
  }
  pairs.p = pairs.q;
  pairs.n_f = -pairs.n_q;
  return pairs;
}

TEST(SqueezeAngleTest, OpposedFlatPatchesSqueezeStraightIntoTheirSurfaces) {
  const auto angle = SqueezeAngle(TwoPatches(0.0), 1.0);
  ASSERT_TRUE(angle.has_value());
  EXPECT_NEAR(*angle, 0.0, 1e-6);
}

TEST(SqueezeAngleTest, PatchesBelowOrAboveAnEquatorSqueezeOffByTheirTilt) {
  for (double tilt : {10.0, 30.0, -30.0}) {
    const auto angle = SqueezeAngle(TwoPatches(tilt * kDegree), 1.0);
    ASSERT_TRUE(angle.has_value());
    EXPECT_NEAR(*angle, std::abs(tilt) * kDegree, 1e-6) << tilt;
  }
}

// Blades opening in a bore push away from each other, into walls whose normals face the bore's
// axis: the same geometry read with release_sign −1 and the normals turned round.
TEST(SqueezeAngleTest, AnInternalGripPushesOutward) {
  Correspondences bore = TwoPatches(20.0 * kDegree);
  bore.n_q = -bore.n_q;
  const auto internal = SqueezeAngle(bore, -1.0);
  const auto as_external = SqueezeAngle(bore, 1.0);
  ASSERT_TRUE(internal.has_value() && as_external.has_value());
  EXPECT_NEAR(*internal, 20.0 * kDegree, 1e-6);
  EXPECT_NEAR(*as_external, std::numbers::pi - 20.0 * kDegree, 1e-6);
}

TEST(SqueezeAngleTest, AFingerWithoutPairsHasNoAngle) {
  Correspondences one_side = TwoPatches(0.0);
  one_side.side.setConstant(1.0);
  EXPECT_FALSE(SqueezeAngle(one_side, 1.0).has_value());
  EXPECT_FALSE(SqueezeAngle(Correspondences{}, 1.0).has_value());
}

}  // namespace
}  // namespace fitgrasp
