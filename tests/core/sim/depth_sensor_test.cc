#include "core/sim/depth_sensor.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"

namespace fitgrasp {
namespace {

CameraDescription Camera() {
  CameraDescription c;
  c.name = "camera_0";
  c.width = 200;
  c.height = 150;
  c.fx = c.fy = 250.0;
  c.cx = 99.5;
  c.cy = 74.5;
  return c;
}

// A wall facing the camera at distance z.
struct Wall {
  explicit Wall(double z) : X_WM(Eigen::Translation3d(0.0, 0.0, z + 0.005)) {}
  TriangleMesh mesh = MakeBoxMesh({20.0, 20.0, 0.01});
  Eigen::Isometry3d X_WM;
  std::vector<RenderItem> Items() const { return {{&mesh, X_WM, -1}}; }
};

// Standard deviation of the returns around `z`.
double Spread(const DepthImage& image, double z) {
  double sum = 0.0;
  int n = 0;
  for (float d : image.depth) {
    if (d <= 0.0f) continue;
    sum += (d - z) * (d - z);
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(DepthSensorTest, NoiseGrowsWithTheSquareOfTheRange) {
  const DepthSensorOptions options{.noise_k = 4e-3, .random_dropout = 0.0, .stereo_baseline = 0.0};
  const Wall near(0.5), far(1.0);

  const absl::StatusOr<DepthImage> a = SimulateDepthSensor(Camera(), near.Items(), options);
  const absl::StatusOr<DepthImage> b = SimulateDepthSensor(Camera(), far.Items(), options);

  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(Spread(*a, 0.5), 4e-3 * 0.25, 0.1e-3);  // 10 % of sigma, 30k samples.
  EXPECT_NEAR(Spread(*b, 1.0), 4e-3 * 1.0, 0.4e-3);
}

TEST(DepthSensorTest, DepthIsQuantisedToTheDepthScale) {
  const CameraDescription camera = Camera();
  const Wall wall(0.73);

  const absl::StatusOr<DepthImage> image = SimulateDepthSensor(camera, wall.Items(), {});

  ASSERT_TRUE(image.ok()) << image.status();
  for (float d : image->depth) {
    if (d <= 0.0f) continue;
    const double units = d / camera.depth_scale;
    ASSERT_NEAR(units, std::round(units), 1e-3);
  }
}

TEST(DepthSensorTest, DropoutsConcentrateAtDepthEdges) {
  const TriangleMesh cube = MakeBoxMesh({0.1, 0.1, 0.1});
  const Wall wall(1.0);
  std::vector<RenderItem> items = wall.Items();
  items.push_back({&cube, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.6)), 3});
  const DepthSensorOptions options{
      .edge_dropout = 1.0, .random_dropout = 0.0, .stereo_baseline = 0.0};

  const DepthImage ideal = RenderDepth(Camera(), items);
  const absl::StatusOr<DepthImage> image = SimulateDepthSensor(Camera(), items, options);

  ASSERT_TRUE(image.ok());
  EXPECT_GT(image->depth_at(99, 74), 0.0f);  // Cube centre.
  EXPECT_GT(image->depth_at(5, 5), 0.0f);    // Wall far from the cube.
  const int cube_edge_u = static_cast<int>(std::lround(99.5 + 250.0 * 0.05 / 0.55));
  EXPECT_EQ(image->depth_at(cube_edge_u, 74), 0.0f);
  EXPECT_GT(ideal.depth_at(cube_edge_u, 74), 0.0f);
}

TEST(DepthSensorTest, StereoPartnerShadowsTheFloorBesideATallBox) {
  const TriangleMesh tower = MakeBoxMesh({0.04, 0.04, 0.3});
  const Wall floor(1.0);
  std::vector<RenderItem> items = floor.Items();
  items.push_back({&tower, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.85)), 1});
  const DepthSensorOptions off{.noise_k = 0.0, .random_dropout = 0.0, .stereo_baseline = 0.0};
  DepthSensorOptions on = off;
  on.stereo_baseline = 0.15;

  const absl::StatusOr<DepthImage> plain = SimulateDepthSensor(Camera(), items, off);
  const absl::StatusOr<DepthImage> stereo = SimulateDepthSensor(Camera(), items, on);

  // The tower top (z = 0.7, x = -0.02) hides the floor between x = -0.093 m and -0.029 m from
  // the partner at x = +0.15 m, while the first imager still sees it: pixels u = 77 .. 92.
  ASSERT_TRUE(plain.ok() && stereo.ok());
  EXPECT_GT(plain->depth_at(85, 74), 0.0f);
  EXPECT_EQ(stereo->depth_at(85, 74), 0.0f);
  EXPECT_GT(stereo->depth_at(60, 74), 0.0f);
}

TEST(DepthSensorTest, SameSeedSameImageOtherSeedOtherNoise) {
  const Wall wall(0.7);

  const absl::StatusOr<DepthImage> a = SimulateDepthSensor(Camera(), wall.Items(), {.seed = 4});
  const absl::StatusOr<DepthImage> b = SimulateDepthSensor(Camera(), wall.Items(), {.seed = 4});
  const absl::StatusOr<DepthImage> c = SimulateDepthSensor(Camera(), wall.Items(), {.seed = 5});

  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->depth, b->depth);
  EXPECT_NE(a->depth, c->depth);
}

TEST(DepthSensorTest, RejectsBadOptionsAndCamerasNamingTheField) {
  CameraDescription zero = Camera();
  zero.depth_scale = 0.0;

  const absl::Status noise = Validate(DepthSensorOptions{.noise_k = -1.0});
  const absl::StatusOr<DepthImage> image = SimulateDepthSensor(zero, {}, {});

  EXPECT_NE(noise.message().find("noise_k"), std::string::npos);
  EXPECT_EQ(image.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(image.status().message().find("depth_scale"), std::string::npos);
}

}  // namespace
}  // namespace fitgrasp
