#include "core/sim/scene_writer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/geometry/cloud_io.h"
#include "core/geometry/mesh_io.h"
#include "core/sim/depth_png.h"

namespace fitgrasp {
namespace {

namespace fs = std::filesystem;

TEST(SceneWriterTest, FolderIsSelfContainedAndReadsBack) {
  SceneOptions options;
  options.seed = 6;
  options.cameras.width = 320;
  options.cameras.height = 240;
  options.cameras.focal_px = 400.0;
  const absl::StatusOr<GeneratedScene> scene = GenerateScene(options);
  ASSERT_TRUE(scene.ok()) << scene.status();
  const fs::path dir = fs::temp_directory_path() / "fitgrasp_scene_writer_test";
  fs::remove_all(dir);

  ASSERT_TRUE(WriteSceneFolder(*scene, dir.string()).ok());

  const absl::StatusOr<SceneDescription> d = LoadSceneDescription((dir / "scene.json").string());
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_EQ(d->objects.size(), scene->description.objects.size());
  EXPECT_TRUE(fs::exists(dir / "preview.png"));
  EXPECT_TRUE(LoadMesh((dir / d->bin.mesh).string()).ok());
  for (const SceneObject& o : d->objects) EXPECT_TRUE(LoadMesh((dir / o.mesh).string()).ok());
  const absl::StatusOr<PointCloud> cloud = LoadPointCloud((dir / d->cloud).string());
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->size(), d->cloud_points);
  EXPECT_EQ(cloud->labels, scene->cloud.labels);
  const absl::StatusOr<DepthImage> depth =
      LoadDepthPng((dir / d->cameras[1].depth_png).string(), d->cameras[1].depth_scale);
  ASSERT_TRUE(depth.ok()) << depth.status();
  EXPECT_EQ(depth->depth, scene->depth[1].depth);
}

}  // namespace
}  // namespace fitgrasp
