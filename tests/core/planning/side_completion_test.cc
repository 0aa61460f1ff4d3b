#include "core/planning/side_completion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <utility>

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
#include "core/geometry/voxel_filter.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

const SideCompletionOptions kOn = {.enabled = true};

using testing::Pose;

// A camera at the origin looks down +z at a floor at z = 0.5: what it sees of `mesh` (posed by
// X_CO, resting on the floor) and of the floor, normals toward the camera.
PointCloud TopView(const TriangleMesh& mesh, const Eigen::Isometry3d& X_CO) {
  const PointCloud floor = testing::TableOnly(0.5, 0.0015);
  const PointCloud part = testing::SampleMesh(mesh, 0.0015, X_CO);
  std::vector<Eigen::Vector3d> p, n;
  for (int i = 0; i < part.size(); ++i) {
    if (part.normals.col(i).z() < -0.2) {  // Faces the camera (looking along +z).
      p.push_back(part.points.col(i));
      n.push_back(part.normals.col(i));
    }
  }
  for (int i = 0; i < floor.size(); ++i) {
    p.push_back(floor.points.col(i));
    n.push_back(floor.normals.col(i));
  }
  return testing::CloudFrom(p, n);
}

// Appends the floor at z = 0.5 (1.5 mm spacing) except under a 2·half_x × 2·half_y footprint,
// turned `yaw` about the vertical, and 2 mm around it (the part hides it from the camera).
void AppendFloorAround(double half_x, double half_y, double yaw, std::vector<Eigen::Vector3d>* p,
                       std::vector<Eigen::Vector3d>* n) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const PointCloud floor = testing::TableOnly(0.5, 0.0015);
  for (int i = 0; i < floor.size(); ++i) {
    const Eigen::Vector3d q = R.transpose() * floor.points.col(i);
    if (std::abs(q.x()) <= half_x + 0.002 && std::abs(q.y()) <= half_y + 0.002) continue;
    p->push_back(floor.points.col(i));
    n->push_back(floor.normals.col(i));
  }
}

// What a depth camera above sees of a 2·half block turned `yaw` about the vertical on the floor
// at z = 0.5: its top face on a 0.75 mm lattice out to the edges (a mesh sampler keeps away from
// them), and the floor around it.
PointCloud SeenFromAbove(const Eigen::Vector3d& half, double yaw) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector3d> p, n;
  const double step = 0.00075;
  for (double x = -half.x(); x <= half.x() + 1e-9; x += step) {
    for (double y = -half.y(); y <= half.y() + 1e-9; y += step) {
      p.push_back(R * Eigen::Vector3d(x, y, 0) + Eigen::Vector3d(0, 0, 0.5 - 2.0 * half.z()));
      n.push_back(-Eigen::Vector3d::UnitZ());
    }
  }
  AppendFloorAround(half.x(), half.y(), yaw, &p, &n);
  return testing::CloudFrom(p, n);
}

PlaneFit Floor() {
  PlaneFit floor;
  floor.normal = Eigen::Vector3d::UnitZ();
  floor.offset = -0.5;
  return floor;
}

TEST(SideCompletionTest, BoxOnTheFloorGetsVerticalWallsDownToTheFloor) {
  // A 20 x 30 x 12 mm block whose side faces the camera cannot see.

  const PointCloud walls =
      CompleteOccludedSides(SeenFromAbove({0.010, 0.015, 0.006}, 0.0), Floor(), kOn);

  ASSERT_GT(walls.size(), 100);
  for (int i = 0; i < walls.size(); ++i) {
    const Eigen::Vector3d p = walls.points.col(i);
    EXPECT_GT(p.z(), 0.488 - 1e-9);  // Between the block's top (z = 0.488) ...
    EXPECT_LT(p.z(), 0.500);         // ... and the floor.
    const bool on_x_side = std::abs(std::abs(p.x()) - 0.010) < 0.001;
    const bool on_y_side = std::abs(std::abs(p.y()) - 0.015) < 0.001;
    EXPECT_TRUE(on_x_side || on_y_side) << p.transpose();
    EXPECT_NEAR(walls.normals.col(i).z(), 0.0, 1e-9);                            // Horizontal, ...
    EXPECT_GT(walls.normals.col(i).dot(Eigen::Vector3d(p.x(), p.y(), 0)), 0.0);  // ... outward.
  }
}

TEST(SideCompletionTest, WallsReachNoDeeperThanMaxDepthBelowTheirEdge) {
  // The same block 18 mm tall (top at z = 0.482): walls 6 mm deep stop 12 mm above the floor.
  SideCompletionOptions shallow = kOn;
  shallow.max_depth = 0.006;
  const PointCloud seen = SeenFromAbove({0.010, 0.015, 0.009}, 0.0);

  const PointCloud full = CompleteOccludedSides(seen, Floor(), kOn);
  const PointCloud cut = CompleteOccludedSides(seen, Floor(), shallow);

  ASSERT_GT(cut.size(), 100);
  EXPECT_GT(full.points.row(2).maxCoeff(), 0.498);  // Without a limit, down to the floor.
  EXPECT_GT(cut.points.row(2).minCoeff(), 0.482 - 1e-9);
  EXPECT_LT(cut.points.row(2).maxCoeff(), 0.482 + 0.006 + 1e-9);
  // The same edges, a point every 1.5 mm below each: 3 of the 11 down an 18 mm side.
  EXPECT_NEAR(static_cast<double>(cut.size()) / full.size(), 3.0 / 11.0, 0.01);
}

TEST(SideCompletionTest, SlantedFacesGetWallsOnTheirPlanesWithTheirNormals) {
  // The block turned 30° about the vertical: its edges run across the height-map grid, which
  // must not turn them into staircases with grid-aligned normals.
  const double yaw = 30.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d half(0.010, 0.015, 0.006);

  const PointCloud walls = CompleteOccludedSides(SeenFromAbove(half, yaw), Floor(), kOn);

  ASSERT_GT(walls.size(), 100);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  int on_face = 0, on_plane = 0, aligned = 0;
  for (int i = 0; i < walls.size(); ++i) {
    const Eigen::Vector3d p_O =
        R.transpose() * (walls.points.col(i) - Eigen::Vector3d(0, 0, 0.5 - half.z()));
    const Eigen::Vector3d n_O = R.transpose() * walls.normals.col(i);
    // The nearer of the two face families (x = ±10 mm, y = ±15 mm), away from the corners.
    const double dx = std::abs(std::abs(p_O.x()) - half.x());
    const double dy = std::abs(std::abs(p_O.y()) - half.y());
    const bool x_face = dx < dy;
    if ((x_face ? std::abs(p_O.y()) > half.y() - 0.003 : std::abs(p_O.x()) > half.x() - 0.003))
      continue;
    ++on_face;
    on_plane += (x_face ? dx : dy) < 0.001;
    const Eigen::Vector3d face_normal = x_face ? Eigen::Vector3d(p_O.x() > 0 ? 1 : -1, 0, 0)
                                               : Eigen::Vector3d(0, p_O.y() > 0 ? 1 : -1, 0);
    aligned += n_O.dot(face_normal) > std::cos(10.0 * std::numbers::pi / 180.0);
  }
  ASSERT_GT(on_face, 100);
  // Sampling leaves each edge ragged by up to a height-map cell; nine in ten wall points lie
  // within 1 mm of their face and within 10° of its normal.
  EXPECT_GT(on_plane, 0.9 * on_face);
  EXPECT_GT(aligned, 0.9 * on_face);
}

// What a camera above sees of a wall 24 mm long (x) and 5 mm thick (y), standing 30 mm tall on
// the floor at z = 0.5 and turned `yaw`: its top face on a 0.75 mm lattice whose long edges are
// ragged (the sensor's dropouts at depth edges: within 1.5 mm of them 6 in 10 points are lost,
// seeded), and the floor around it.
PointCloud ThinWallWithRaggedEdges(double yaw) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double half_x = 0.012, half_y = 0.0025;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -half_x; x <= half_x + 1e-9; x += 0.00075) {
    for (double y = -half_y; y <= half_y + 1e-9; y += 0.00075) {
      const bool near_long_edge = std::abs(y) > half_y - 0.0015;
      if (near_long_edge && uniform(random) < 0.6) continue;
      p.push_back(R * Eigen::Vector3d(x, y, 0) + Eigen::Vector3d(0, 0, 0.47));
      n.push_back(-Eigen::Vector3d::UnitZ());
    }
  }
  AppendFloorAround(half_x, half_y, yaw, &p, &n);
  return testing::CloudFrom(p, n);
}

// The largest and the mean turn of the walls on the wall's two long sides (away from its ends)
// from the sides' normals, radians.
std::pair<double, double> LongSideWallTurn(const PointCloud& walls, double yaw) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double largest = 0.0, sum = 0.0;
  int count = 0;
  for (int i = 0; i < walls.size(); ++i) {
    const Eigen::Vector3d p_O = R.transpose() * walls.points.col(i);
    const Eigen::Vector3d n_O = R.transpose() * walls.normals.col(i);
    if (std::abs(p_O.x()) > 0.012 - 0.003 || std::abs(n_O.y()) < 0.7) continue;  // Ends.
    const double turn = std::acos(std::min(1.0, std::abs(n_O.y())));
    largest = std::max(largest, turn);
    sum += turn;
    ++count;
  }
  EXPECT_GT(count, 50);
  return {largest, sum / std::max(1, count)};
}

TEST(SideCompletionTest, WallsAlongAThinWallsRaggedEdgesTakeTheEdgesWholeLength) {
  // Thin-pad grippers close across such a wall (an L-profile's leg standing up): pads turned
  // 1.5-2.3° off its sides touch them at opposite ends and do not hold it, and 10 mm of a ragged
  // edge does not give its direction that well (mean 2.5° off here). Fitted over 30 mm first,
  // the walls are within 1° of their sides on average (0.9°).
  const double yaw = 0.35;
  const PointCloud cloud = ThinWallWithRaggedEdges(yaw);
  SideCompletionOptions shorter = kOn;
  shorter.longest_edge_fit_radius = 0.0;
  SideCompletionOptions longer = kOn;
  longer.longest_edge_fit_radius = 0.030;

  const auto [largest_short, mean_short] =
      LongSideWallTurn(CompleteOccludedSides(cloud, Floor(), shorter), yaw);
  const auto [largest_long, mean_long] =
      LongSideWallTurn(CompleteOccludedSides(cloud, Floor(), longer), yaw);

  const double degree = std::numbers::pi / 180.0;
  std::printf("long sides: largest %.2f°, mean %.2f° (10 mm); %.2f°, %.2f° (30 mm)\n",
              largest_short / degree, mean_short / degree, largest_long / degree,
              mean_long / degree);
  EXPECT_LT(mean_long, 1.0 * degree);
  EXPECT_LT(mean_long, 0.5 * mean_short);
  EXPECT_LT(largest_long, largest_short);
}

// Only the top face of a block (what a bin's region holds once cut above its floor): every edge
// lies on the cloud's border.
PointCloud TopFaceOnly(const Eigen::Vector3d& half, double yaw) {
  const PointCloud all = SeenFromAbove(half, yaw);
  std::vector<Eigen::Vector3d> p, n;
  for (int i = 0; i < all.size(); ++i) {
    if (all.points(2, i) > 0.499) continue;  // The floor.
    p.push_back(all.points.col(i));
    n.push_back(all.normals.col(i));
  }
  return testing::CloudFrom(p, n);
}

TEST(SideCompletionTest, BinContentsWithoutFloorPointsGetWallsOnEverySide) {
  const Eigen::Vector3d half(0.010, 0.015, 0.006);

  const PointCloud walls =
      CompleteOccludedSides(TopFaceOnly(half, 0.0), Floor(), kOn, /*floor_beyond_extent=*/true);
  const PointCloud cut = CompleteOccludedSides(TopFaceOnly(half, 0.0), Floor(), kOn);

  // Wall points per side: +x, −x, +y, −y.
  auto per_side = [&](const PointCloud& w) {
    std::array<int, 4> count = {0, 0, 0, 0};
    for (int i = 0; i < w.size(); ++i) {
      const Eigen::Vector3d nrm = w.normals.col(i);
      count[std::abs(nrm.x()) > std::abs(nrm.y()) ? (nrm.x() > 0 ? 0 : 1)
                                                  : (nrm.y() > 0 ? 2 : 3)] += 1;
    }
    return count;
  };
  for (int side : per_side(walls)) EXPECT_GT(side, 50);
  // Without the flag the border is where the cloud was cut: nothing is known beyond it.
  EXPECT_EQ(cut.size(), 0);
}

// A hexagonal prism's top face (`across_flats`, turned `yaw`) as the simulator's clouds hold
// it: camera pixels 0.75 mm apart, thinned on a 1.5 mm voxel grid; no floor points.
PointCloud HexTopFace(double across_flats, double yaw, double top_z) {
  const double r = 0.5 * across_flats / std::cos(std::numbers::pi / 6.0);
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -r; x <= r; x += 0.00075) {
    for (double y = -r; y <= r; y += 0.00075) {
      bool inside = true;
      for (int side = 0; side < 6; ++side) {
        const double a = yaw + side * std::numbers::pi / 3.0;
        inside = inside && x * std::cos(a) + y * std::sin(a) <= 0.5 * across_flats;
      }
      if (!inside) continue;
      p.emplace_back(x, y, top_z);
      n.push_back(-Eigen::Vector3d::UnitZ());
    }
  }
  return VoxelThin(testing::CloudFrom(p, n), 0.0015);
}

TEST(SideCompletionTest, HexPrismWallsFollowItsSixSides) {
  // A 17 mm hex standoff standing 30 mm tall: the flat pads close on two opposite sides, and
  // walls whose normals wander between the sides tilt the pads into the corners. A side holds
  // only 6-7 boundary points on the voxel staircase: nine in ten walls within 15° of it.
  const double af = 0.017, yaw = 0.2;
  const PointCloud walls = CompleteOccludedSides(HexTopFace(af, yaw, 0.470), Floor(), kOn,
                                                 /*floor_beyond_extent=*/true);

  ASSERT_GT(walls.size(), 200);
  int away_from_corners = 0, aligned = 0, on_plane = 0;
  for (int i = 0; i < walls.size(); ++i) {
    const Eigen::Vector2d q = walls.points.col(i).head<2>();
    // The side the point is on: the one it lies farthest out along.
    int side = 0;
    double farthest = -1.0;
    for (int s2 = 0; s2 < 6; ++s2) {
      const double a = yaw + s2 * std::numbers::pi / 3.0;
      const double d = q.dot(Eigen::Vector2d(std::cos(a), std::sin(a)));
      if (d > farthest) {
        farthest = d;
        side = s2;
      }
    }
    const double a = yaw + side * std::numbers::pi / 3.0;
    const Eigen::Vector2d normal(std::cos(a), std::sin(a));
    const double along = q.dot(Eigen::Vector2d(-normal.y(), normal.x()));
    if (std::abs(along) > 0.5 * af * std::tan(std::numbers::pi / 6.0) - 0.002) continue;
    ++away_from_corners;
    aligned +=
        walls.normals.col(i).head<2>().dot(normal) > std::cos(15.0 * std::numbers::pi / 180.0);
    on_plane += std::abs(farthest - 0.5 * af) < 0.001;
  }
  ASSERT_GT(away_from_corners, 100);
  EXPECT_GT(aligned, 0.9 * away_from_corners);
  EXPECT_GT(on_plane, 0.9 * away_from_corners);
}

// What a camera above sees of a 17 mm hexagon bar, 30 mm long along x, lying on a flat on the
// floor at z = 0.5: its top face (|y| <= 4.9 mm) and its two upper faces tilted 60°, on a
// 0.75 mm lattice thinned on 1.5 mm, and the floor around it.
PointCloud HexBarLyingOnAFlat() {
  const double af = 0.017, half_length = 0.015;
  const double corner = 0.5 * af / std::cos(std::numbers::pi / 6.0);  // 9.8 mm.
  const double tan60 = std::tan(std::numbers::pi / 3.0);
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -half_length; x <= half_length + 1e-9; x += 0.00075) {
    for (double y = -corner; y <= corner + 1e-9; y += 0.00075) {
      const double a = std::abs(y);
      const bool top = a <= 0.5 * corner;
      const double h = top ? af : 0.5 * af + (corner - a) * tan60;
      p.emplace_back(x, y, 0.5 - h);
      n.push_back(top ? Eigen::Vector3d(0, 0, -1)
                      : Eigen::Vector3d(0, std::copysign(std::sin(std::numbers::pi / 3.0), y),
                                        -std::cos(std::numbers::pi / 3.0)));
    }
  }
  AppendFloorAround(half_length, corner, 0.0, &p, &n);
  return VoxelThin(testing::CloudFrom(p, n), 0.0015);
}

// Its end faces are hexagons: below the top face's ends and the tilted faces' ends alike. The
// tilted faces' long sides are a silhouette (the lower faces turn back in) and get no wall.
TEST(SideCompletionTest, AHexBarLyingOnAFlatGetsEndWallsBelowItsTiltedFacesToo) {
  const PointCloud seen = HexBarLyingOnAFlat();
  SideCompletionOptions top_only = kOn;
  top_only.max_end_edge_tilt = 0.0;

  const PointCloud walls = CompleteOccludedSides(seen, Floor(), kOn);
  const PointCloud top_walls = CompleteOccludedSides(seen, Floor(), top_only);

  // Wall points below the tilted faces' ends (|y| beyond the top face's 4.9 mm) and along the
  // bar's long sides.
  auto count = [](const PointCloud& w, int* under_tilted_ends, int* along_sides, int* on_ends) {
    *under_tilted_ends = *along_sides = *on_ends = 0;
    for (int i = 0; i < w.size(); ++i) {
      const Eigen::Vector3d q = w.points.col(i);
      const bool end = std::abs(q.x()) > 0.013;
      if (end && std::abs(q.y()) > 0.0055) {
        ++*under_tilted_ends;
        *on_ends += std::abs(std::abs(q.x()) - 0.015) < 0.001 &&
                    std::abs(w.normals.col(i).x()) > std::cos(15.0 * std::numbers::pi / 180.0);
      }
      if (!end && std::abs(q.y()) > 0.0055) ++*along_sides;
    }
  };
  int tilted_ends = 0, sides = 0, on_ends = 0;
  count(walls, &tilted_ends, &sides, &on_ends);
  int top_tilted_ends = 0, top_sides = 0, top_on_ends = 0;
  count(top_walls, &top_tilted_ends, &top_sides, &top_on_ends);
  EXPECT_GT(tilted_ends, 60);  // Two ends, 4 mm a side beyond the top face, down to the floor.
  EXPECT_GT(on_ends, 0.9 * tilted_ends);
  EXPECT_EQ(sides, 0);
  EXPECT_EQ(top_tilted_ends, 0);
  EXPECT_EQ(top_sides, 0);
  EXPECT_GT(top_walls.size(), 40);  // The top face's ends still get theirs.
  std::printf("hex bar end walls: %d points below the tilted faces' ends (%d on the end planes)\n",
              tilted_ends, on_ends);
}

// A 30 x 20 x 10 mm block pitched `tilt` about y, its +x end down on the floor at z = 0.5 and
// its -x end raised: its top face on a 0.75 mm lattice (the camera at the origin looks down +z),
// and the floor around it. Its end faces are square to the top face, 10° off vertical: the +x one
// undercut, the -x one overhanging the floor.
struct TiltedBlock {
  Eigen::Vector3d half{0.015, 0.010, 0.005};
  Eigen::Matrix3d R;
  Eigen::Vector3d centre;
};

TiltedBlock PitchedBlock(double tilt) {
  TiltedBlock b;
  b.R = Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  b.centre = Eigen::Vector3d(0, 0, 0.5 - std::sin(tilt) * b.half.x() - std::cos(tilt) * b.half.z());
  return b;
}

PointCloud SeenFromAbove(const TiltedBlock& b) {
  std::vector<Eigen::Vector3d> p, n;
  const double step = 0.00075;
  for (double x = -b.half.x(); x <= b.half.x() + 1e-9; x += step) {
    for (double y = -b.half.y(); y <= b.half.y() + 1e-9; y += step) {
      p.push_back(b.centre + b.R * Eigen::Vector3d(x, y, -b.half.z()));
      n.push_back(b.R * Eigen::Vector3d(0, 0, -1));
    }
  }
  AppendFloorAround(b.half.x(), b.half.y(), 0.0, &p, &n);
  return testing::CloudFrom(p, n);
}

TEST(SideCompletionTest, WallsBelowATiltedFaceLeanWithIt) {
  const TiltedBlock block = PitchedBlock(10.0 * std::numbers::pi / 180.0);
  const PointCloud seen = SeenFromAbove(block);
  SideCompletionOptions upright = kOn;
  upright.max_wall_lean = 0.0;

  // Per end wall point within the end face's height: how far it stands outside that face, and
  // whether its normal is the face's within 5°. The long sides' walls stay vertical.
  struct Ends {
    int points = 0, on_face = 0, square = 0, sides = 0, vertical_sides = 0;
    double worst = 0.0;
  };
  auto measure = [&](const PointCloud& walls) {
    Ends e;
    for (int i = 0; i < walls.size(); ++i) {
      const Eigen::Vector3d q_O = block.R.transpose() * (walls.points.col(i) - block.centre);
      const Eigen::Vector3d n_O = block.R.transpose() * walls.normals.col(i);
      if (std::abs(q_O.y()) > block.half.y() - 0.001) {
        if (std::abs(q_O.x()) > block.half.x() - 0.004) continue;  // A corner: either wall.
        ++e.sides;
        e.vertical_sides += std::abs(walls.normals.col(i).z()) < 0.05;
        continue;
      }
      if (std::abs(q_O.x()) < block.half.x() - 0.004 || q_O.z() > block.half.z()) continue;
      const double out = std::abs(q_O.x()) - block.half.x();
      ++e.points;
      e.on_face += std::abs(out) < 0.0005;
      e.square += std::abs(n_O.x()) > std::cos(5.0 * std::numbers::pi / 180.0);
      e.worst = std::max(e.worst, std::abs(out));
    }
    return e;
  };
  const Ends leaning = measure(CompleteOccludedSides(seen, Floor(), kOn));
  const Ends straight = measure(CompleteOccludedSides(seen, Floor(), upright));

  ASSERT_GT(leaning.points, 40);  // Two ends, 20 mm wide, 10 mm of face below each edge.
  EXPECT_GT(leaning.on_face, 0.9 * leaning.points);
  EXPECT_GT(leaning.square, 0.9 * leaning.points);
  EXPECT_LT(leaning.worst, 0.001);
  EXPECT_GT(straight.worst, 0.0012);  // Vertical walls: 1.5 mm off at the bottom.
  EXPECT_GT(leaning.sides, 40);
  EXPECT_EQ(leaning.vertical_sides, leaning.sides);
  std::printf(
      "tilted block end walls: %d points, %d within 0.5 mm of the end faces, worst %.2f mm "
      "(%.2f mm standing straight)\n",
      leaning.points, leaning.on_face, 1e3 * leaning.worst, 1e3 * straight.worst);
}

// A 30 x 20 x 10 mm block standing flat whose top face slopes down 10° over its last 5 mm at
// both x ends (a bevel), seen from above on a 0.75 mm lattice with the floor around it. Its end
// faces are vertical.
PointCloud BevelledBlockSeenFromAbove() {
  const double hx = 0.015, hy = 0.010, top = 0.490, bevel = 0.005;
  const double slope = std::tan(10.0 * std::numbers::pi / 180.0);
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -hx; x <= hx + 1e-9; x += 0.00075) {
    for (double y = -hy; y <= hy + 1e-9; y += 0.00075) {
      const double run = std::max(0.0, std::abs(x) - (hx - bevel));
      p.emplace_back(x, y, top + run * slope);  // Lower toward the floor (+z).
      n.push_back(run > 0.0 ? Eigen::Vector3d(std::copysign(slope, x), 0, -1).normalized()
                            : Eigen::Vector3d(0, 0, -1));
    }
  }
  AppendFloorAround(hx, hy, 0.0, &p, &n);
  return testing::CloudFrom(p, n);
}

TEST(SideCompletionTest, WallsBelowABevelAlongTheEdgeStayVertical) {
  // Read from the 1.5-6 mm behind the edge alone, the face slopes 10°; 6-12 mm back it is flat,
  // so the walls do not lean (without that far band 288 of them lean, measured by removing it).
  const PointCloud walls = CompleteOccludedSides(BevelledBlockSeenFromAbove(), Floor(), kOn);

  int ends = 0, tilted = 0;
  for (int i = 0; i < walls.size(); ++i) {
    const Eigen::Vector3d q = walls.points.col(i);
    if (std::abs(q.x()) < 0.013 || std::abs(q.y()) > 0.009) continue;  // End walls, no corners.
    ++ends;
    tilted += std::abs(walls.normals.col(i).z()) > std::sin(3.0 * std::numbers::pi / 180.0);
  }
  ASSERT_GT(ends, 40);
  EXPECT_EQ(tilted, 0);
  std::printf("bevelled block end walls: %d of %d leaning\n", tilted, ends);
}

// A gear's top face lying flat (10 mm tall) around an 8 mm bore the cameras do not see into:
// beyond its edge lies nothing for 8 mm, then the far rim at the same height. The wall goes
// down to the highest level seen within the look-ahead: 4 cells of 2 mm reach the far rim and
// leave the bore without a wall, 2 cells end in the bore (grippers/small_bore looks 2 ahead).
// (Jitter seeds 1-8: 66-132 wall points in 8-11 of 12 sectors looking 2 ahead, 0-30 in 0-3
// looking 4 ahead.)
TEST(SideCompletionTest, ASmallBoreGetsAWallOnlyWithALookAheadShorterThanItsDiameter) {
  const PointCloud cloud = testing::JitteredHeightField(
      0.03, 0.0009, 0.0, 3, [](double x, double y) -> std::optional<double> {
        const double r = std::hypot(x, y);
        if (r < 0.004) return std::nullopt;
        return r < 0.014 ? 0.49 : 0.5;
      });
  // Wall points in the bore, and in how many of its twelve 30° sectors.
  auto in_bore = [&](int look_ahead) {
    SideCompletionOptions options = kOn;
    options.look_ahead_cells = look_ahead;
    const PointCloud walls = CompleteOccludedSides(cloud, Floor(), options);
    int points = 0;
    std::array<bool, 12> sector = {};
    for (int i = 0; i < walls.size(); ++i) {
      const Eigen::Vector3d p = walls.points.col(i);
      if (std::hypot(p.x(), p.y()) > 0.0045) continue;
      ++points;
      const double a = std::atan2(p.y(), p.x()) + std::numbers::pi;
      sector[static_cast<size_t>(std::min(11.0, a / (std::numbers::pi / 6.0)))] = true;
    }
    return std::pair<int, int>(points,
                               static_cast<int>(std::count(sector.begin(), sector.end(), true)));
  };
  const auto [near_points, near_sectors] = in_bore(2);
  const auto [far_points, far_sectors] = in_bore(4);
  EXPECT_GE(near_sectors, 8);
  EXPECT_GE(near_points, 2 * far_points + 20);
  EXPECT_LE(far_sectors, 3);
  std::printf("bore walls: look-ahead 2: %d points in %d of 12 sectors; 4: %d in %d\n", near_points,
              near_sectors, far_points, far_sectors);
}

TEST(SideCompletionTest, RoundShaftGetsNoPointInsideIt) {
  const Eigen::Isometry3d X_CO = Pose({0, 0, 0.49}, {0, 0, 0});  // A 20 mm shaft along x.

  const PointCloud walls =
      CompleteOccludedSides(TopView(testing::CylinderAlongX(0.010, 0.08), X_CO), Floor(), kOn);

  for (int i = 0; i < walls.size(); ++i) {
    const Eigen::Vector3d p = walls.points.col(i);
    if (std::abs(p.x()) > 0.040 - 0.002) continue;  // The end discs are vertical faces: walls.
    const double r = std::hypot(p.y(), p.z() - 0.49);
    EXPECT_GT(r, 0.010 - 0.0015) << "virtual point inside the shaft at " << p.transpose();
  }
}

TEST(SideCompletionTest, DisabledOrWithoutNormalsAddsNothing) {
  const PointCloud view = TopView(MakeBoxMesh({0.02, 0.03, 0.012}), Pose({0, 0, 0.494}, {0, 0, 0}));
  PointCloud bare = view;
  bare.normals.resize(3, 0);

  EXPECT_EQ(CompleteOccludedSides(view, Floor(), {.enabled = false}).size(), 0);
  EXPECT_EQ(CompleteOccludedSides(bare, Floor(), kOn).size(), 0);
}

}  // namespace
}  // namespace fitgrasp
