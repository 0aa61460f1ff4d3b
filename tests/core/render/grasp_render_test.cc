#include "core/render/grasp_render.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/image/png_file.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

TEST(GraspRenderTest, FittedViewShowsTheWholeCloud) {
  const PointCloud cloud = testing::TableOnly();

  const PinholeView view = FitView(cloud, 640, 480);

  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(-0.1, -0.1, 0.5), Eigen::Vector3d(0.1, 0.1, 0.5)}) {
    const double u = view.fx * p.x() / p.z() + view.cx, v = view.fy * p.y() / p.z() + view.cy;
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, view.width);
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, view.height);
  }
  EXPECT_LE(view.width, 640);
  EXPECT_LE(view.height, 480);
}

TEST(GraspRenderTest, DrawsTheBestGraspInGreenWhereItProjects) {
  const PointCloud cloud = testing::ShaftOnTable();
  GraspCandidate g;
  g.X_CG = testing::Pose({0.0, 0.0, 0.49}, {0, 0, 0});
  g.width = 0.020;
  const PinholeView view = FitView(cloud, 640, 480);
  const std::string path =
      (std::filesystem::temp_directory_path() / "fitgrasp_render_test.png").string();

  ASSERT_TRUE(RenderGrasps(cloud, testing::DefaultGripper(), {g}, view, path).ok());

  const absl::StatusOr<cv::Mat> read = ReadPng(path, PngPixels::kBgr8);
  ASSERT_TRUE(read.ok()) << read.status();
  const cv::Mat& image = *read;
  ASSERT_EQ(image.cols, view.width);
  int green = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
      green += c[1] > 200 && c[0] < 80 && c[2] < 80;
    }
  }
  EXPECT_GT(green, 50);  // The finger and palm outlines.
  std::filesystem::remove(path);
}

TEST(GraspRenderTest, EmptyCloudIsAnError) {
  EXPECT_EQ(RenderGrasps({}, testing::DefaultGripper(), {}, {}, "/tmp/x.png").code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace fitgrasp
