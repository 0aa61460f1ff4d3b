#include "core/sim/object_library.h"

#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/geometry/triangle_mesh.h"
#include "core/gripper/gripper_yaml.h"
#include "tests/core/sim/mesh_oracles.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

constexpr double kChordTolerance = 2e-4;  // Polygonised round parts are slightly undersized.

TEST(ObjectLibraryTest, HasAtLeast25PartsOfManyCategoriesWithUniqueIds) {
  const std::vector<LibraryObjectInfo>& parts = ListLibraryObjects();

  std::set<std::string> ids, categories;
  for (const LibraryObjectInfo& p : parts) {
    ids.insert(p.id);
    categories.insert(p.category);
  }

  EXPECT_GE(parts.size(), 25u);
  EXPECT_EQ(ids.size(), parts.size());
  EXPECT_GE(categories.size(), 15u);
  EXPECT_EQ(ListLibraryCategories().size(), categories.size());
}

TEST(ObjectLibraryTest, EveryPartIsClosedOutwardAndWatertight) {
  for (const LibraryObjectInfo& info : ListLibraryObjects()) {
    const absl::StatusOr<LibraryObject> part = MakeLibraryObject(info.id);
    ASSERT_TRUE(part.ok()) << part.status();

    EXPECT_TRUE(testing::IsClosedManifold(part->mesh)) << info.id;
    EXPECT_GT(SignedVolume(part->mesh), 1e-7) << info.id;  // > 0.1 cm^3, outward.
  }
}

TEST(ObjectLibraryTest, EveryPartFitsTheDefaultGripperOnItsStatedFeature) {
  const GripperModel& gripper = testing::DefaultGripper();

  for (const LibraryObjectInfo& info : ListLibraryObjects()) {
    const absl::StatusOr<LibraryObject> part = MakeLibraryObject(info.id);
    ASSERT_TRUE(part.ok()) << part.status();
    const GraspFeature& f = info.grasp;
    const std::vector<double> t = testing::LineCrossings(part->mesh, f.p_OF, f.axis_O);
    ASSERT_GE(t.size(), 2u) << info.id;

    const double chord = t.back() - t.front();
    EXPECT_TRUE(testing::PointInMesh(part->mesh, f.p_OF)) << info.id;
    EXPECT_NEAR(chord, f.width, kChordTolerance) << info.id << ": " << f.description;
    EXPECT_GE(chord, gripper.min_width()) << info.id;
    EXPECT_LE(chord, gripper.max_width()) << info.id;
  }
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

TEST(ObjectLibraryTest, EveryPartNamesAShippedGripperWhoseStrokeHoldsItsFeature) {
  std::set<std::string> used;
  for (const LibraryObjectInfo& info : ListLibraryObjects()) {
    const absl::StatusOr<GripperModel> gripper = LoadGripperByNameOrPath(info.gripper);
    ASSERT_TRUE(gripper.ok()) << info.id << ": " << gripper.status();
    used.insert(info.gripper);
    if (gripper->grip() == GripKind::kInternal) {
      // Held from inside: the stroke must hold the bore about the part's z axis, the gap
      // between the inner two crossings of a line along x just off the axis (off the mesh's
      // edges, which would count twice).
      const absl::StatusOr<LibraryObject> part = MakeLibraryObject(info.id);
      ASSERT_TRUE(part.ok()) << part.status();
      const std::vector<double> t = testing::LineCrossings(
          part->mesh, Eigen::Vector3d(0.0, 1e-5, 3e-4), Eigen::Vector3d::UnitX());
      ASSERT_EQ(t.size(), 4u) << info.id << ": not a ring about z";
      EXPECT_GE(t[2] - t[1], gripper->min_width()) << info.id;
      EXPECT_LE(t[2] - t[1], gripper->max_width()) << info.id;
      continue;
    }
    if (info.gripper == "thin_pad") {
      // Held across a wall: the thinnest chord of the material through the feature point.
      const absl::StatusOr<LibraryObject> part = MakeLibraryObject(info.id);
      ASSERT_TRUE(part.ok()) << part.status();
      double thinnest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& axis : {kX, kY, kZ}) {
        double below = -std::numeric_limits<double>::infinity();
        double above = std::numeric_limits<double>::infinity();
        for (const double t : testing::LineCrossings(part->mesh, info.grasp.p_OF, axis)) {
          if (t < 0.0) below = std::max(below, t);
          if (t > 0.0) above = std::min(above, t);
        }
        thinnest = std::min(thinnest, above - below);
      }
      EXPECT_GE(thinnest, gripper->min_width()) << info.id;
      EXPECT_LE(thinnest, gripper->max_width()) << info.id;
      continue;
    }
    EXPECT_GE(info.grasp.width, gripper->min_width()) << info.id;
    EXPECT_LE(info.grasp.width, gripper->max_width()) << info.id;
  }
  EXPECT_EQ(used, (std::set<std::string>{"bar", "bore", "default", "flat_pad", "narrow_pad", "pin",
                                         "plate", "small_bore", "thin_pad", "washer"}));
}

TEST(ObjectLibraryTest, MeshesAreDeterministic) {
  const std::string id = ListLibraryObjects().back().id;

  const absl::StatusOr<LibraryObject> a = MakeLibraryObject(id);
  const absl::StatusOr<LibraryObject> b = MakeLibraryObject(id);

  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->mesh.vertices, b->mesh.vertices);
  EXPECT_EQ(a->mesh.triangles, b->mesh.triangles);
}

TEST(ObjectLibraryTest, UnknownIdIsInvalidArgumentNamingIt) {
  const absl::StatusOr<LibraryObject> part = MakeLibraryObject("no_such_part");

  ASSERT_FALSE(part.ok());
  EXPECT_EQ(part.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(part.status().message().find("no_such_part"), std::string::npos);
}

}  // namespace
}  // namespace fitgrasp
