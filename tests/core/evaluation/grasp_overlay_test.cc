#include "core/evaluation/grasp_overlay.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/image/png_file.h"
#include "tests/core/evaluation/synthetic_scene.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

TEST(GraspOverlayTest, DrawsGreenAndRedGraspsOverTheDepthImage) {
  const auto folder = testing::FreshTempDir("scene");
  testing::WriteSyntheticScene(folder, {});
  const GroundTruthScene scene = *GroundTruthScene::Load(folder.string());
  SceneEvaluation e{folder.string(), {PlannedGrasp{}, PlannedGrasp{}}, {}};
  GraspVerdict good;
  good.success = true;
  good.reason = "ok";
  good.X_WG = testing::TopDownGrasp({-0.05, 0.0, 0.04});
  good.width = 0.02;
  GraspVerdict bad = good;
  bad.success = false;
  bad.reason = "no_force_closure";
  bad.X_WG = testing::TopDownGrasp({0.05, 0.0, 0.04});
  e.verdicts = {good, bad};
  const std::string out = (folder / "overlay.png").string();

  const absl::Status status = DrawGraspOverlay(scene, testing::DefaultGripper(), e, out);

  ASSERT_TRUE(status.ok()) << status;
  const absl::StatusOr<cv::Mat> read = ReadPng(out, PngPixels::kBgr8);
  ASSERT_TRUE(read.ok()) << read.status();
  const cv::Mat& image = *read;
  ASSERT_EQ(image.cols, 640);
  ASSERT_EQ(image.rows, 480);
  // The grasps straddle x = ∓0.05 m at 0.66 m depth: about ±43 px from the centre column.
  cv::Mat green, red;
  cv::inRange(image.colRange(0, 320), cv::Scalar(0, 180, 0), cv::Scalar(90, 255, 90), green);
  cv::inRange(image.colRange(320, 640), cv::Scalar(0, 0, 180), cv::Scalar(90, 90, 255), red);
  EXPECT_GT(cv::countNonZero(green), 50);
  EXPECT_GT(cv::countNonZero(red), 50);
}

TEST(GraspOverlayTest, MissingDepthImageIsNotFound) {
  const auto folder = testing::FreshTempDir("scene");
  testing::WriteSyntheticScene(folder, {});
  std::filesystem::remove(folder / "depth_0.png");
  const GroundTruthScene scene = *GroundTruthScene::Load(folder.string());

  const absl::Status status = DrawGraspOverlay(scene, testing::DefaultGripper(), {}, "x.png");

  EXPECT_EQ(status.code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace fitgrasp
