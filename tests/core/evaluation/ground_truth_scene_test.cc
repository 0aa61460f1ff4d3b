#include "core/evaluation/ground_truth_scene.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/evaluation/synthetic_scene.h"

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;

constexpr double kTolerance = 1e-9;

TEST(GroundTruthSceneTest, LoadsObjectsAndBinInOrder) {
  const auto folder = testing::FreshTempDir("scene");
  testing::WriteSyntheticScene(folder,
                               {testing::BoxObject("a", {0.02, 0.02, 0.02}, {0.01, 0.02, 0.01}),
                                testing::CylinderObject("b", 0.01, 0.05, {-0.05, 0.0, 0.01})});

  const auto scene = GroundTruthScene::Load(folder.string());

  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_EQ(scene->num_obstacles(), 3);
  EXPECT_EQ(scene->obstacle(0).name, "object_1");
  EXPECT_EQ(scene->obstacle(1).name, "object_2");
  EXPECT_TRUE(scene->obstacle(2).is_bin);
  EXPECT_NEAR((scene->obstacle(0).p_Wcom - Eigen::Vector3d(0.01, 0.02, 0.01)).norm(), 0,
              kTolerance);
  EXPECT_NEAR(scene->obstacle(0).radius, std::sqrt(3.0) * 0.01, kTolerance);
  EXPECT_EQ(scene->cloud_camera().name, "camera_0");
}

TEST(GroundTruthSceneTest, BuildsTheBinFromItsSizeWhenItHasNoMesh) {
  const auto folder = testing::FreshTempDir("scene");
  testing::WriteSyntheticScene(folder, {}, /*bin_mesh=*/false);

  const auto scene = GroundTruthScene::Load(folder.string());

  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_EQ(scene->num_obstacles(), 1);
  const SceneObstacle& bin = scene->obstacle(0);
  EXPECT_NEAR(bin.bounds_W.max().x(), 0.16, kTolerance);        // 0.30 / 2 + 0.01 wall.
  EXPECT_NEAR(bin.bounds_W.min().z(), -0.01, kTolerance);       // Floor slab below z = 0.
  EXPECT_TRUE(scene->surface(0).Contains({0.155, 0.0, 0.05}));  // Inside the +x wall.
  EXPECT_FALSE(scene->surface(0).Contains({0.0, 0.0, 0.05}));   // The bin's inside is free.
}

TEST(GroundTruthSceneTest, MissingFolderAndMeshAreNamed) {
  const auto folder = testing::FreshTempDir("scene");
  testing::WriteSyntheticScene(folder, {testing::BoxObject("a", {0.02, 0.02, 0.02}, {0, 0, 0.01})});
  std::filesystem::remove(folder / "meshes" / "a.stl");

  const auto no_folder = GroundTruthScene::Load((folder / "nope").string());
  const auto no_mesh = GroundTruthScene::Load(folder.string());

  EXPECT_EQ(no_folder.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(no_folder.status().message(), HasSubstr("nope"));
  EXPECT_EQ(no_mesh.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(no_mesh.status().message(), HasSubstr("object_1"));
}

TEST(GroundTruthSceneTest, RejectsASceneWithoutTheCloudCamera) {
  SceneDescription d = testing::SyntheticDescription({});
  d.cameras.clear();

  const auto scene = GroundTruthScene::Create(d, testing::FreshTempDir("scene").string());

  EXPECT_EQ(scene.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(scene.status().message(), HasSubstr("camera_0"));
}

TEST(GroundTruthSceneTest, RejectsABinWithoutMeshOrSize) {
  SceneDescription d = testing::SyntheticDescription({}, /*bin_mesh=*/false);
  d.bin.inner_size = {0.0, 0.2};

  const auto scene = GroundTruthScene::Create(d, testing::FreshTempDir("scene").string());

  EXPECT_EQ(scene.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(scene.status().message(), HasSubstr("inner size x"));
}

}  // namespace
}  // namespace fitgrasp
