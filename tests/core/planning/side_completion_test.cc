#include "core/planning/side_completion.h"

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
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
  PointCloud out;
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
  out.points.resize(3, static_cast<Eigen::Index>(p.size()));
  out.normals.resize(3, static_cast<Eigen::Index>(p.size()));
  for (size_t i = 0; i < p.size(); ++i) {
    out.points.col(static_cast<Eigen::Index>(i)) = p[i];
    out.normals.col(static_cast<Eigen::Index>(i)) = n[i];
  }
  return out;
}

PlaneFit Floor() {
  PlaneFit floor;
  floor.normal = Eigen::Vector3d::UnitZ();
  floor.offset = -0.5;
  return floor;
}

TEST(SideCompletionTest, BoxOnTheFloorGetsVerticalWallsDownToTheFloor) {
  // A 20 x 30 x 12 mm block whose side faces the camera cannot see.
  const TriangleMesh box = MakeBoxMesh({0.020, 0.030, 0.012});

  const PointCloud walls =
      CompleteOccludedSides(TopView(box, Pose({0, 0, 0.494}, {0, 0, 0})), Floor(), kOn);

  ASSERT_GT(walls.size(), 100);
  for (int i = 0; i < walls.size(); ++i) {
    const Eigen::Vector3d p = walls.points.col(i);
    EXPECT_GT(p.z(), 0.488 - 1e-9);  // Between the block's top (z = 0.488) ...
    EXPECT_LT(p.z(), 0.500);         // ... and the floor.
    const bool on_x_side = std::abs(std::abs(p.x()) - 0.010) < 0.002;
    const bool on_y_side = std::abs(std::abs(p.y()) - 0.015) < 0.002;
    EXPECT_TRUE(on_x_side || on_y_side) << p.transpose();
    EXPECT_NEAR(walls.normals.col(i).z(), 0.0, 1e-9);                            // Horizontal, ...
    EXPECT_GT(walls.normals.col(i).dot(Eigen::Vector3d(p.x(), p.y(), 0)), 0.0);  // ... outward.
  }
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
