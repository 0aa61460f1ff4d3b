#include "core/sim/cloud_fusion.h"

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
#include "core/sim/camera_rig.h"
#include "core/sim/depth_renderer.h"

namespace fitgrasp {
namespace {

constexpr double kOnSurface = 1e-5;  // Float depth of an ideal render.

// A floor with its top face at world z = 0 and a labelled 4 cm cube standing on it, seen by the
// default rig.
struct FloorAndCube {
  FloorAndCube() {
    cameras = *MakeCameraRig({});
    items = {{&floor, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.005)), -1},
             {&cube, Eigen::Isometry3d(Eigen::Translation3d(0.03, 0.01, 0.02)), 5}};
    for (const CameraDescription& c : cameras) images.push_back(RenderDepth(c, items));
  }
  TriangleMesh floor = MakeBoxMesh({2.0, 2.0, 0.01});
  TriangleMesh cube = MakeBoxMesh({0.04, 0.04, 0.04});
  std::vector<CameraDescription> cameras;
  std::vector<RenderItem> items;
  std::vector<DepthImage> images;
};

TEST(CloudFusionTest, FusedPointsLieOnTheSurfacesInCameraZeroFrame) {
  const FloorAndCube scene;

  const absl::StatusOr<PointCloud> cloud =
      FuseCameraClouds(scene.images, scene.cameras, 0, {.voxel = 0.0});

  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->frame_id, "camera_0");
  EXPECT_EQ(cloud->size(), scene.images[0].valid_count() + scene.images[1].valid_count());
  const Eigen::Matrix3Xd p_W = scene.cameras[0].X_WC * cloud->points;
  for (int i = 0; i < cloud->size(); ++i) {
    if (cloud->labels[i] == -1) {
      ASSERT_NEAR(p_W(2, i), 0.0, kOnSurface) << i;
    } else {
      ASSERT_EQ(cloud->labels[i], 5);
      const Eigen::Vector3d q = p_W.col(i) - Eigen::Vector3d(0.03, 0.01, 0.02);
      ASSERT_LE(q.cwiseAbs().maxCoeff(), 0.02 + kOnSurface) << i;
    }
  }
}

TEST(CloudFusionTest, NormalsAreUnitAndFaceTheCameras) {
  const FloorAndCube scene;

  const absl::StatusOr<PointCloud> cloud = FuseCameraClouds(scene.images, scene.cameras, 0);

  ASSERT_TRUE(cloud.ok()) << cloud.status();
  ASSERT_TRUE(cloud->has_normals() && cloud->has_labels());
  const Eigen::Matrix3d R_WC = scene.cameras[0].X_WC.linear();
  int up = 0, floor = 0;
  for (int i = 0; i < cloud->size(); ++i) {
    ASSERT_NEAR(cloud->normals.col(i).norm(), 1.0, 1e-6);
    if (cloud->labels[i] != -1) continue;
    ++floor;
    up += (R_WC * cloud->normals.col(i)).z() > 0.99 ? 1 : 0;
  }
  EXPECT_GT(up, 0.97 * floor);  // All but the points at the cube's foot.
}

TEST(CloudFusionTest, CropKeepsOnlyPointsInTheBox) {
  const FloorAndCube scene;
  AlignedBox cube_box{{0.005, -0.015, 0.001}, {0.055, 0.035, 0.05}};

  const absl::StatusOr<PointCloud> cloud =
      FuseCameraClouds(scene.images, scene.cameras, 0, {.crop_W = cube_box});

  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_GT(cloud->size(), 500);
  for (int32_t label : cloud->labels) ASSERT_EQ(label, 5);
}

TEST(CloudFusionTest, RejectsMismatchedInputs) {
  const FloorAndCube scene;

  const absl::StatusOr<PointCloud> one = FuseCameraClouds({scene.images[0]}, scene.cameras, 0);
  const absl::StatusOr<PointCloud> target = FuseCameraClouds(scene.images, scene.cameras, 2);

  EXPECT_EQ(one.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(target.status().message().find("target camera 2"), std::string::npos);
}

}  // namespace
}  // namespace fitgrasp
