#include "core/sim/depth_renderer.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"

namespace fitgrasp {
namespace {

constexpr double kPlaneTolerance = 1e-6;   // Float storage of an exact plane depth.
constexpr double kSphereTolerance = 5e-5;  // Polygonised sphere (256 x 128) vs the true one.

CameraDescription Camera() {
  CameraDescription c;
  c.name = "camera_0";
  c.width = 160;
  c.height = 120;
  c.fx = c.fy = 200.0;
  c.cx = 79.5;
  c.cy = 59.5;
  return c;  // At the world origin, looking along +z.
}

Eigen::Vector3d Ray(const CameraDescription& c, int u, int v) {
  return {(u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0};
}

TEST(DepthRendererTest, FrontoParallelPlaneHasItsDistanceEverywhere) {
  const TriangleMesh slab = MakeBoxMesh({4.0, 4.0, 0.01});
  const Eigen::Isometry3d X_WM(Eigen::Translation3d(0.0, 0.0, 0.605));

  const DepthImage image = RenderDepth(Camera(), {{&slab, X_WM, 7}});

  for (size_t k = 0; k < image.depth.size(); ++k) {
    ASSERT_NEAR(image.depth[k], 0.6, kPlaneTolerance) << k;
    ASSERT_EQ(image.label[k], 7);
  }
  EXPECT_NEAR(image.cos_incidence[image.index(80, 60)], 1.0, 1e-3);
}

TEST(DepthRendererTest, TiltedPlaneMatchesRayPlaneIntersection) {
  const CameraDescription camera = Camera();
  const TriangleMesh slab = MakeBoxMesh({4.0, 4.0, 0.01});
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.translate(Eigen::Vector3d(0.0, 0.0, 0.8))
      .rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d n = X_WM.linear().col(2);
  const double offset = n.dot(X_WM * Eigen::Vector3d(0.0, 0.0, -0.005));  // Face toward camera.

  const DepthImage image = RenderDepth(camera, {{&slab, X_WM, 1}});

  for (int v = 0; v < camera.height; v += 7) {
    for (int u = 0; u < camera.width; u += 7) {
      const double expected = offset / n.dot(Ray(camera, u, v));
      ASSERT_NEAR(image.depth_at(u, v), expected, kPlaneTolerance) << u << "," << v;
    }
  }
}

TEST(DepthRendererTest, SphereMatchesRaySphereIntersection) {
  const CameraDescription camera = Camera();
  const double R = 0.05;
  std::vector<Eigen::Vector2d> profile;
  for (int i = 0; i <= 128; ++i) {
    const double a = -std::numbers::pi / 2 + std::numbers::pi * i / 128;
    profile.emplace_back(R * std::cos(a), R * std::sin(a));
  }
  const absl::StatusOr<TriangleMesh> sphere = RevolveProfile(profile, 256);
  ASSERT_TRUE(sphere.ok()) << sphere.status();
  const Eigen::Vector3d c(0.01, -0.02, 0.5);

  const DepthImage image =
      RenderDepth(camera, {{&*sphere, Eigen::Isometry3d(Eigen::Translation3d(c)), 2}});

  int checked = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d d = Ray(camera, u, v);
      const double b = d.dot(c), disc = b * b - d.squaredNorm() * (c.squaredNorm() - R * R);
      const double miss2 = c.squaredNorm() - b * b / d.squaredNorm();  // Ray-centre distance^2.
      if (miss2 > 0.81 * R * R) continue;  // Miss, or too close to the silhouette.
      const double expected = (b - std::sqrt(disc)) / d.squaredNorm();
      EXPECT_NEAR(image.depth_at(u, v), expected, kSphereTolerance) << u << "," << v;
      EXPECT_EQ(image.label[image.index(u, v)], 2);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(DepthRendererTest, NearerMeshOccludesAndLabelsItsPixels) {
  const CameraDescription camera = Camera();
  const TriangleMesh slab = MakeBoxMesh({4.0, 4.0, 0.01});
  const TriangleMesh cube = MakeBoxMesh({0.1, 0.1, 0.1});
  const Eigen::Isometry3d X_WS(Eigen::Translation3d(0.0, 0.0, 1.005));
  const Eigen::Isometry3d X_WC(Eigen::Translation3d(0.0, 0.0, 0.55));

  const DepthImage image = RenderDepth(camera, {{&slab, X_WS, -1}, {&cube, X_WC, 4}});

  EXPECT_NEAR(image.depth_at(80, 60), 0.5, kPlaneTolerance);
  EXPECT_EQ(image.label[image.index(80, 60)], 4);
  EXPECT_NEAR(image.depth_at(2, 2), 1.0, kPlaneTolerance);
  EXPECT_EQ(image.label[image.index(2, 2)], -1);
}

TEST(DepthRendererTest, EmptySceneHasNoReturns) {
  const DepthImage image = RenderDepth(Camera(), {});

  EXPECT_EQ(image.valid_count(), 0);
  EXPECT_EQ(image.width, 160);
}

}  // namespace
}  // namespace fitgrasp
