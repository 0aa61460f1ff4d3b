#include "core/fitting/bore_centre.h"

#include <cmath>
#include <functional>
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

// A part's top face at z = -5 mm around an 8 mm bore about the z axis, out to 9 mm, sampled on a
// 0.8 mm grid (a camera's pixels, not aligned with the bore), normals along -z; no wall points,
// as a camera above a small bore sees it; and the floor through the bore at z = +5 mm. Points
// of the face are kept where `keep(x, y)`.
ScenePyramid TopFaceAroundBore(const std::function<bool(double, double)>& keep) {
  const double step = 0.0008;
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -0.0093; x <= 0.0093; x += step) {
    for (double y = -0.0091; y <= 0.0091; y += step) {
      const double r = std::hypot(x, y);
      if (r < 0.004) {
        p.emplace_back(x, y, 0.005);
      } else if (r <= 0.009 && keep(x, y)) {
        p.emplace_back(x, y, -0.005);
      } else {
        continue;
      }
      n.emplace_back(0.0, 0.0, -1.0);
    }
  }
  return *ScenePyramid::Build(testing::CloudFrom(p, n));
}

// The blades' tips end 4 mm past the grasp point, above the floor seen through the bore.
constexpr double kTipZ = 0.004;

TEST(RimCentreTest, FindsAnEightMillimetreBoresAxisFromItsTopFaceAlone) {
  const ScenePyramid scene = TopFaceAroundBore([](double, double) { return true; });
  // A fit 0.8 mm off the axis, tilted 3°, its blades 7.4 mm apart.
  const Eigen::Isometry3d X_CG =
      testing::Pose(Eigen::Vector3d(0.0006, -0.0005, 0.0), Eigen::Vector3d(0.05, 0.0, 0.0));

  const std::optional<BoreRim> rim = RimCentre(scene, X_CG, 0.0037, kTipZ);

  ASSERT_TRUE(rim.has_value());
  EXPECT_LT(rim->centre_C.head<2>().norm(), 1e-4);  // 0.02 mm.
  EXPECT_NEAR(rim->centre_C.z(), -0.005, 1e-9);     // On the top face.
  EXPECT_NEAR(rim->axis_C.z(), 1.0, 1e-9);          // Into the bore.
  EXPECT_GE(rim->radius, 0.004);                    // No face point lies inside the rim ...
  EXPECT_LT(rim->radius, 0.0043);                   // ... and the grid leaves little gap: 4.08.
  EXPECT_EQ(rim->sectors, 24);
  // The grasp moved onto the axis at its own height, its approach turned down the bore.
  EXPECT_LT(rim->X_CG.translation().norm(), 1e-4);
  EXPECT_NEAR(rim->X_CG.linear().col(2).z(), 1.0, 1e-9);
}

TEST(RimCentreTest, AFaceThinnedNextToItsNearEdgeMovesTheCentreLess) {
  // The cameras drop the face's pixels next to a depth jump: here within 0.8 mm of the rim over
  // a quarter of it (|angle| < 45° about +x).
  const ScenePyramid scene = TopFaceAroundBore([](double x, double y) {
    return std::hypot(x, y) > 0.0048 || std::abs(std::atan2(y, x)) > 0.25 * std::numbers::pi;
  });

  const std::optional<BoreRim> rim =
      RimCentre(scene, testing::Pose({0, 0, 0}, {0, 0, 0}), 0.0037, kTipZ);

  ASSERT_TRUE(rim.has_value());
  // The largest empty circle moves toward the gap by less than the gap is deep.
  EXPECT_GT(rim->centre_C.x(), 0.0);
  EXPECT_LT(rim->centre_C.x(), 0.0005);  // 0.30 mm.
  EXPECT_LT(std::abs(rim->centre_C.y()), 2e-4);
}

TEST(RimCentreTest, AFitOnAChordFarOffTheAxisNeedsTheWiderSearch) {
  // Blades that fit the bore at a chord 3.5 mm off its axis: beyond the default 2.5 mm search
  // the best centre lies at the search's end, which is refused; within 5 mm it is the axis.
  const ScenePyramid scene = TopFaceAroundBore([](double, double) { return true; });
  const Eigen::Isometry3d X_CG = testing::Pose({0.0, 0.0035, 0.0}, {0, 0, 0});

  EXPECT_FALSE(RimCentre(scene, X_CG, 0.0037, kTipZ).has_value());
  const std::optional<BoreRim> rim = RimCentre(scene, X_CG, 0.0037, kTipZ, {.search = 0.005});

  ASSERT_TRUE(rim.has_value());
  EXPECT_LT(rim->centre_C.head<2>().norm(), 1e-4);
  EXPECT_LT(rim->X_CG.translation().head<2>().norm(), 1e-4);
}

TEST(RimCentreTest, HalfAFaceOrAnotherSizeOfBoreGivesNoRim) {
  const ScenePyramid half = TopFaceAroundBore([](double x, double) { return x > 0.0; });
  const ScenePyramid whole = TopFaceAroundBore([](double, double) { return true; });
  const Eigen::Isometry3d X_CG = testing::Pose({0, 0, 0}, {0, 0, 0});

  EXPECT_FALSE(RimCentre(half, X_CG, 0.0037, kTipZ).has_value());
  EXPECT_FALSE(RimCentre(whole, X_CG, 0.0007, kTipZ).has_value());  // A 1.4 mm bore expected.
  EXPECT_FALSE(RimCentre(whole, X_CG, 0.0055, kTipZ).has_value());  // An 11 mm one.
  // The fingertips below the top face: no face above them.
  EXPECT_FALSE(RimCentre(whole, X_CG, 0.0037, -0.006).has_value());
}

}  // namespace
}  // namespace fitgrasp
