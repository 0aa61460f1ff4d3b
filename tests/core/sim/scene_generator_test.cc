#include "core/sim/scene_generator.h"

#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_primitives.h"
#include "tests/core/sim/fcl_oracle.h"

namespace fitgrasp {
namespace {

// Light scenes at a quarter of the pixels keep the tests quick; the code paths are the same.
SceneOptions Small(uint64_t seed) {
  SceneOptions o;
  o.seed = seed;
  o.cameras.width = 320;
  o.cameras.height = 240;
  o.cameras.focal_px = 400.0;
  return o;
}

std::vector<testing::PlacedMesh> Bodies(const GeneratedScene& s) {
  std::vector<testing::PlacedMesh> bodies = {{&s.bin_mesh, s.description.bin.X_WB}};
  for (size_t k = 0; k < s.description.objects.size(); ++k) {
    bodies.push_back({&s.models[s.object_model[k]].mesh, s.description.objects[k].X_WO});
  }
  return bodies;
}

TEST(SceneGeneratorTest, LightClutterHasThreeToSixPartsAndALabelledCloud) {
  const absl::StatusOr<GeneratedScene> scene = GenerateScene(Small(3));

  ASSERT_TRUE(scene.ok()) << scene.status();
  const SceneDescription& d = scene->description;
  EXPECT_GE(d.objects.size(), 3u);
  EXPECT_LE(d.objects.size(), 6u);
  EXPECT_EQ(d.cloud_frame, "camera_0");
  EXPECT_EQ(d.cloud_points, scene->cloud.size());
  EXPECT_TRUE(scene->cloud.has_normals() && scene->cloud.has_labels());
  const std::set<int32_t> labels(scene->cloud.labels.begin(), scene->cloud.labels.end());
  EXPECT_TRUE(labels.count(-1));
  for (const SceneObject& o : d.objects) EXPECT_TRUE(labels.count(o.id)) << o.name;
}

TEST(SceneGeneratorTest, HeavyClutterHasAtLeastTwentyPartsThatDoNotInterpenetrate) {
  SceneOptions options = Small(8);
  options.clutter = ClutterLevel::kHeavy;

  const absl::StatusOr<GeneratedScene> scene = GenerateScene(options);

  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_GE(scene->description.objects.size(), 20u);
  const std::vector<std::string> hits = testing::FindInterpenetrations(Bodies(*scene));
  EXPECT_TRUE(hits.empty()) << hits.front();
}

TEST(SceneGeneratorTest, SameSeedGivesAnIdenticalCloud) {
  const absl::StatusOr<GeneratedScene> a = GenerateScene(Small(11));
  const absl::StatusOr<GeneratedScene> b = GenerateScene(Small(11));
  const absl::StatusOr<GeneratedScene> c = GenerateScene(Small(12));

  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_TRUE(a->cloud.points == b->cloud.points);
  EXPECT_TRUE(a->cloud.normals == b->cloud.normals);
  EXPECT_EQ(a->cloud.labels, b->cloud.labels);
  EXPECT_EQ(a->depth[1].depth, b->depth[1].depth);
  EXPECT_FALSE(a->cloud.points.cols() == c->cloud.points.cols() &&
               a->cloud.points == c->cloud.points);
}

TEST(SceneGeneratorTest, CategorySubsetDrawsOnlyThoseCategories) {
  SceneOptions options = Small(2);
  options.categories = {"nut", "washer"};
  options.num_objects = 5;

  const absl::StatusOr<GeneratedScene> scene = GenerateScene(options);

  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_EQ(scene->description.objects.size(), 5u);
  for (const SceneObject& o : scene->description.objects) {
    EXPECT_TRUE(o.category == "nut" || o.category == "washer") << o.category;
    EXPECT_EQ(o.mesh, "meshes/" + o.library_id + ".stl");
  }
}

TEST(SceneGeneratorTest, UserMeshInMillimetresDropsIntoTheBin) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "fitgrasp_user_block_mm.stl").string();
  ASSERT_TRUE(SaveMeshStl(path, MakeBoxMesh({30.0, 20.0, 12.0})).ok());
  SceneOptions options = Small(4);
  options.use_library = false;
  options.user_meshes = {path};
  options.user_mesh_scale = 0.001;
  options.num_objects = 3;

  const absl::StatusOr<GeneratedScene> scene = GenerateScene(options);

  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_EQ(scene->models.size(), 1u);
  EXPECT_NEAR(BoundingBox(scene->models[0].mesh.vertices).Extent().x(), 0.03, 1e-6);
  for (const SceneObject& o : scene->description.objects) {
    EXPECT_EQ(o.name, "fitgrasp_user_block_mm");
    EXPECT_EQ(o.category, "user");
    EXPECT_TRUE(o.library_id.empty());
    EXPECT_LT(o.X_WO.translation().z(), 0.05);  // Lies in the bin.
  }
}

TEST(SceneGeneratorTest, BadInputGetsAClearError) {
  SceneOptions zero = Small(1);
  zero.num_objects = 0;
  SceneOptions missing = Small(1);
  missing.user_meshes = {"/nonexistent/part.stl"};
  SceneOptions small_bin = Small(1);
  small_bin.library_ids = {"shaft_d16_l110"};
  small_bin.bin.inner_size = {0.07, 0.05};
  SceneOptions away = Small(1);
  away.cameras.target_B = Eigen::Vector3d(0.0, 0.0, 3.0);
  SceneOptions category = Small(1);
  category.categories = {"spring"};

  const absl::Status z = GenerateScene(zero).status();
  const absl::Status m = GenerateScene(missing).status();
  const absl::Status b = GenerateScene(small_bin).status();
  const absl::Status a = GenerateScene(away).status();
  const absl::Status c = GenerateScene(category).status();

  EXPECT_NE(z.message().find("number of objects = 0"), std::string::npos) << z;
  EXPECT_EQ(m.code(), absl::StatusCode::kNotFound) << m;
  EXPECT_NE(m.message().find("/nonexistent/part.stl"), std::string::npos) << m;
  EXPECT_NE(b.message().find("does not fit the bin"), std::string::npos) << b;
  EXPECT_NE(a.message().find("looks away from the bin"), std::string::npos) << a;
  EXPECT_NE(c.message().find("unknown object category 'spring'"), std::string::npos) << c;
}

}  // namespace
}  // namespace fitgrasp
