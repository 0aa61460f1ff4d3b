#include "core/planning/flat_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

// WasherOnTable's table as the support plane, oriented up (toward the camera at the origin).
PlaneFit Table() {
  PlaneFit plane;
  plane.normal = -Eigen::Vector3d::UnitZ();
  plane.offset = 0.5;
  return plane;
}

FlatPartOptions On() { return {.min_height = 0.0012}; }

FlatParts Find(PointCloud* cloud, const FlatPartOptions& options = On()) {
  return FindFlatParts(
      cloud, Table(), [](int) { return true; }, options);
}

double Radius(const PointCloud& cloud, int i) { return cloud.points.col(i).head<2>().norm(); }

// The fender washer M10 of the simulator's library (26 mm across, 10.5 mm bore, 2 mm thick) in
// 0.9 mm of depth noise: no point's own height tells it from the floor (the floor's reach past
// 2 mm, the washer's below 1 mm), its neighbourhoods' medians do.
TEST(FlatPartsTest, FindsA2mmWasherInFloorNoiseAndDrawsItsBoreWithinHalfAMillimetre) {
  PointCloud cloud = testing::WasherOnTable(0.002, 0.00525, 0.013, 7);
  const PointCloud measured = cloud;

  const FlatParts flat = Find(&cloud);

  ASSERT_EQ(flat.parts, 1);
  int ring = 0, ring_found = 0, floor = 0, in_bore = 0;
  double innermost = 1.0, outermost = 0.0;
  for (int i = 0; i < cloud.size(); ++i) {
    const double r = Radius(measured, i);
    const FlatPartRole role = flat.role[static_cast<size_t>(i)];
    if (role == FlatPartRole::kFlatPart) {
      innermost = std::min(innermost, r);
      in_bore += r < 0.00525 - 0.0005;
      outermost = std::max(outermost, r);
      // Moved onto the part's median height along the plane's normal, normal up.
      EXPECT_NEAR(0.5 - cloud.points(2, i), 0.002, 0.0002);
      EXPECT_DOUBLE_EQ(cloud.points(0, i), measured.points(0, i));
      EXPECT_NEAR(cloud.normals(2, i), -1.0, 1e-12);
    } else {
      EXPECT_EQ(cloud.points.col(i), measured.points.col(i));
    }
    if (r > 0.0065 && r < 0.0118) {  // The ring away from its edges.
      ++ring;
      ring_found += role == FlatPartRole::kFlatPart;
    }
    if (r < 0.0035 || (r > 0.015 && r < 0.03)) {  // The floor in the bore and around it.
      EXPECT_EQ(role, FlatPartRole::kFloor) << r;
      ++floor;
    }
  }
  // Nearly all of the ring, and its edges within a millimetre, at most three points more than
  // 0.5 mm into the bore (noise seeds 1-9: 358-375 of 369-378 ring points, edges at 4.33-4.96
  // and 13.39-13.67 mm, 0-3 points).
  EXPECT_GE(ring_found, ring * 96 / 100);
  EXPECT_GT(innermost, 0.00525 - 0.0011);
  EXPECT_LT(innermost, 0.00525 + 0.0005);
  EXPECT_GT(outermost, 0.013 - 0.0005);
  EXPECT_LT(outermost, 0.013 + 0.0011);
  EXPECT_LE(in_bore, 3);
  EXPECT_GT(flat.floor_points, floor);
  std::printf(
      "washer: %d part points, %d of %d inside the ring, edges at %.2f (5.25) and %.2f mm (13), "
      "%d points 0.5 mm into the bore\n",
      flat.part_points, ring_found, ring, 1e3 * innermost, 1e3 * outermost, in_bore);
}

TEST(FlatPartsTest, FloorNoiseAloneHoldsNoFlatPart) {
  for (uint64_t seed : {1, 2, 3}) {
    PointCloud cloud = testing::WasherOnTable(0.0, 0.0, 0.0, seed);

    const FlatParts flat = Find(&cloud);

    EXPECT_EQ(flat.parts, 0) << seed;
    EXPECT_EQ(flat.part_points, 0) << seed;
    EXPECT_GT(flat.floor_points, cloud.size() * 99 / 100) << seed;
  }
}

// A part 20 mm tall standing in the bin (its top face seen 20 mm up, within 12 mm of the axis)
// with a skirt 3 mm up around its foot (12-16 mm out: a flange, or the noise at a depth jump):
// the skirt lies within the floor margin like a washer, but it is the taller part's. Higher
// points stand beside all of it, so it is left as it is; without that rule
// (max_beside_higher = 1) the same skirt is taken for a flat part.
TEST(FlatPartsTest, ASkirtAroundATallerPartIsNoFlatPart) {
  PointCloud cloud = testing::JitteredHeightField(0.1, 0.0009, 0.0009, 4, [](double x, double y) {
    const double r = std::hypot(x, y);
    return 0.5 - (r < 0.012 ? 0.02 : (r <= 0.016 ? 0.003 : 0.0));
  });
  PointCloud unruled = cloud;
  FlatPartOptions without_foot_rule = On();
  without_foot_rule.max_beside_higher = 1.0;
  const PointCloud measured = cloud;

  const FlatParts flat = Find(&cloud);
  const FlatParts taken = Find(&unruled, without_foot_rule);

  EXPECT_EQ(flat.parts, 0);
  EXPECT_EQ(taken.parts, 1);
  int skirt = 0, left = 0;
  for (int i = 0; i < cloud.size(); ++i) {
    const double r = Radius(measured, i);
    if (r > 0.0125 && r < 0.0155) {
      ++skirt;
      left += flat.role[static_cast<size_t>(i)] == FlatPartRole::kOther;
    }
  }
  EXPECT_GE(left, skirt * 9 / 10);  // Neither flattened nor floor: an obstacle, fitted as before.
  EXPECT_TRUE(cloud.points == measured.points);
}

TEST(FlatPartsTest, OffByDefault) {
  PointCloud cloud = testing::WasherOnTable(0.002, 0.00525, 0.013, 7);
  const PointCloud measured = cloud;

  const FlatParts flat = Find(&cloud, {});

  EXPECT_EQ(flat.parts, 0);
  EXPECT_EQ(flat.floor_points, 0);
  EXPECT_EQ(flat.role.size(), static_cast<size_t>(cloud.size()));
  EXPECT_TRUE(cloud.points == measured.points);
}

}  // namespace
}  // namespace fitgrasp
