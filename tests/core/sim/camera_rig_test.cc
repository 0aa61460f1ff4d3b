#include "core/sim/camera_rig.h"

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

TEST(CameraRigTest, TwoCamerasLookDownIntoTheBinFromBothSides) {
  const BinDescription bin;

  const absl::StatusOr<std::vector<CameraDescription>> rig = MakeCameraRig(bin);

  ASSERT_TRUE(rig.ok()) << rig.status();
  ASSERT_EQ(rig->size(), 2u);
  for (const CameraDescription& c : *rig) {
    const Eigen::Matrix3d R = c.X_WC.linear();
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT(R.col(2).z(), -0.95);  // +z of C looks down.
    EXPECT_TRUE(CheckCameraSeesBin(c, bin).ok());
  }
  EXPECT_EQ((*rig)[0].name, "camera_0");
  EXPECT_LT((*rig)[0].X_WC.translation().y(), 0.0);
  EXPECT_GT((*rig)[1].X_WC.translation().y(), 0.0);
}

TEST(CameraRigTest, CameraAimedAboveItselfLooksAwayFromTheBin) {
  CameraRigOptions options;
  options.target_B = Eigen::Vector3d(0.0, 0.0, 2.0);

  const absl::StatusOr<std::vector<CameraDescription>> rig = MakeCameraRig({}, options);

  ASSERT_FALSE(rig.ok());
  EXPECT_EQ(rig.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(rig.status().message().find("looks away from the bin"), std::string::npos);
}

TEST(CameraRigTest, BinOutsideTheImageIsReported) {
  CameraRigOptions options;
  options.target_B = Eigen::Vector3d(3.0, 0.0, 0.0);

  const absl::StatusOr<std::vector<CameraDescription>> rig = MakeCameraRig({}, options);

  ASSERT_FALSE(rig.ok());
  EXPECT_NE(rig.status().message().find("outside its 640x480 image"), std::string::npos);
}

TEST(CameraRigTest, RejectsBadOptionsNamingThem) {
  const absl::Status focal = Validate(CameraRigOptions{.focal_px = -1.0});
  const absl::Status size = Validate(CameraRigOptions{.width = 0});

  EXPECT_NE(focal.message().find("focal"), std::string::npos);
  EXPECT_NE(size.message().find("image size"), std::string::npos);
}

}  // namespace
}  // namespace fitgrasp
