#include "core/planning/pad_alignment.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::Pose;

constexpr double kDegree = std::numbers::pi / 180.0;

// Angle between the jaw axis y_G of `X_CG` and the slab's normal ±y, degrees.
double JawTiltDegrees(const Eigen::Isometry3d& X_CG) {
  return std::acos(std::min(1.0, std::abs(X_CG.linear().col(1).y()))) / kDegree;
}

// A 10 mm slab (faces at y = ±5 mm, 40 mm square) between 20 mm square flat pads, and fits
// turned off its faces as ISF leaves them beside a wall.
class PadAlignmentTest : public ::testing::Test {
 protected:
  PadAlignmentTest()
      : gripper_(testing::FlatPadGripper(0.004, 0.030, 0.012)),
        slab_(testing::SlabFaces(0.010, 0.040, 0.0005)),
        pyramid_(*ScenePyramid::Build(slab_)) {}

  // The jaw turned by `yaw` about the approach z_G and `roll` about x_G, 11 mm open.
  IsfResult TurnedFit(const ScenePyramid& pyramid, double yaw, double roll) const {
    const Eigen::Isometry3d X_CG =
        Pose({0.0, 0.0005, 0.0}, {0, 0, 0}) *
        Eigen::Isometry3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
    return EvaluateFit(gripper_, pyramid, X_CG, 0.011);
  }

  GripperModel gripper_;
  PointCloud slab_;
  ScenePyramid pyramid_;
};

TEST_F(PadAlignmentTest, TurnsPadsOntoTheFacesAndClosesThemOnThePlanes) {
  const IsfResult turned = TurnedFit(pyramid_, 8.0 * kDegree, 5.0 * kDegree);
  ASSERT_TRUE(turned.ok()) << turned.reason;
  ASSERT_GT(JawTiltDegrees(turned.X_CG), 9.0);

  const absl::StatusOr<IsfResult> aligned = AlignPadsToFaces(gripper_, pyramid_, turned, {});

  ASSERT_TRUE(aligned.ok()) << aligned.status();
  EXPECT_LT(JawTiltDegrees(aligned->X_CG), 0.2);
  EXPECT_NEAR(aligned->width, 0.010, 0.0001);
  EXPECT_NEAR(aligned->X_CG.translation().y(), 0.0, 0.0001);
  EXPECT_FALSE(aligned->width_at_limit);
  EXPECT_LT(aligned->point_to_plane_rms, turned.point_to_plane_rms);
}

TEST_F(PadAlignmentTest, NoisyFacesStillTurnThePadsWithinADegree) {
  const ScenePyramid noisy = *ScenePyramid::Build(testing::Perturb(slab_, 0.0003, 0.3, /*seed=*/7));
  const IsfResult turned = TurnedFit(noisy, -6.0 * kDegree, 4.0 * kDegree);
  ASSERT_TRUE(turned.ok()) << turned.reason;

  const absl::StatusOr<IsfResult> aligned = AlignPadsToFaces(gripper_, noisy, turned, {});

  ASSERT_TRUE(aligned.ok()) << aligned.status();
  EXPECT_LT(JawTiltDegrees(aligned->X_CG), 1.0);
  EXPECT_NEAR(aligned->width, 0.010, 0.0003);
}

TEST_F(PadAlignmentTest, WithOneFaceFittedTheJawTurnsOntoItAndKeepsItsWidth) {
  // The +y face is only a 1 mm strip along x: too narrow to say how it is turned.
  std::vector<Eigen::Vector3d> p, n;
  for (int i = 0; i < slab_.size(); ++i) {
    if (slab_.points(1, i) > 0.0 && std::abs(slab_.points(2, i)) > 0.0005) continue;
    p.push_back(slab_.points.col(i));
    n.push_back(slab_.normals.col(i));
  }
  const ScenePyramid strip = *ScenePyramid::Build(testing::CloudFrom(p, n));
  const IsfResult turned = TurnedFit(strip, 7.0 * kDegree, 0.0);
  ASSERT_TRUE(turned.ok()) << turned.reason;

  const absl::StatusOr<IsfResult> aligned = AlignPadsToFaces(gripper_, strip, turned, {});

  ASSERT_TRUE(aligned.ok()) << aligned.status();
  EXPECT_LT(JawTiltDegrees(aligned->X_CG), 0.2);
  EXPECT_DOUBLE_EQ(aligned->width, turned.width);
}

TEST_F(PadAlignmentTest, AFitThatWouldTurnFurtherThanAllowedIsLeftAsItIs) {
  const IsfResult turned = TurnedFit(pyramid_, 8.0 * kDegree, 0.0);
  ASSERT_TRUE(turned.ok()) << turned.reason;
  PadAlignmentOptions options;
  options.max_turn = 5.0 * kDegree;

  const absl::StatusOr<IsfResult> aligned =
      AlignPadsToFaces(gripper_, pyramid_, turned, {}, options);

  ASSERT_TRUE(aligned.ok()) << aligned.status();
  EXPECT_TRUE(aligned->X_CG.isApprox(turned.X_CG));
  EXPECT_DOUBLE_EQ(aligned->width, turned.width);
}

TEST_F(PadAlignmentTest, FacesTooNarrowToShowTheirTurnLeaveTheFit) {
  const IsfResult turned = TurnedFit(pyramid_, 8.0 * kDegree, 0.0);
  ASSERT_TRUE(turned.ok()) << turned.reason;
  PadAlignmentOptions options;
  options.min_spread = 0.02;  // More than a 20 mm pad's points can spread.

  const absl::StatusOr<IsfResult> aligned =
      AlignPadsToFaces(gripper_, pyramid_, turned, {}, options);

  ASSERT_TRUE(aligned.ok()) << aligned.status();
  EXPECT_TRUE(aligned->X_CG.isApprox(turned.X_CG));
}

TEST_F(PadAlignmentTest, PadsOnARoundPartAreLeftToSeating) {
  // A 20 mm round part standing along the approach axis between the pads: the points under each
  // pad curve 2–4 mm away from its tangent line, no plane.
  const ScenePyramid round =
      *ScenePyramid::Build(testing::SampleMesh(testing::CylinderAlongX(0.010, 0.030), 0.0005,
                                               Pose({0, 0, 0}, {0, std::numbers::pi / 2.0, 0})));
  const Eigen::Isometry3d X_CG = Pose({0.0, 0.0, 0.0}, {0, 0, 5.0 * kDegree});
  const IsfResult fit = EvaluateFit(gripper_, round, X_CG, 0.021);
  ASSERT_TRUE(fit.ok()) << fit.reason;

  const absl::StatusOr<IsfResult> kept = AlignPadsToFaces(gripper_, round, fit, {});
  PadAlignmentOptions any_face;
  any_face.max_face_rms = 0.0;
  const absl::StatusOr<IsfResult> turned = AlignPadsToFaces(gripper_, round, fit, {}, any_face);

  ASSERT_TRUE(kept.ok()) << kept.status();
  EXPECT_TRUE(kept->X_CG.isApprox(fit.X_CG));
  ASSERT_TRUE(turned.ok()) << turned.status();
  EXPECT_FALSE(turned->X_CG.isApprox(fit.X_CG));
}

TEST_F(PadAlignmentTest, CurvedFingertipsAndBadOptionsAreErrorsNamingThem) {
  EXPECT_TRUE(HasFlatPads(gripper_));
  EXPECT_FALSE(HasFlatPads(testing::DefaultGripper()));
  const IsfResult turned = TurnedFit(pyramid_, 8.0 * kDegree, 0.0);

  const absl::StatusOr<IsfResult> grooves =
      AlignPadsToFaces(testing::DefaultGripper(), pyramid_, turned, {});
  ASSERT_EQ(grooves.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(grooves.status().message().find("'default'"), std::string::npos) << grooves.status();

  PadAlignmentOptions bad;
  bad.max_turn = -0.1;
  const absl::Status status = Validate(bad);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("-0.1"), std::string::npos) << status;
  bad = {};
  bad.min_points = 2;
  EXPECT_EQ(Validate(bad).code(), absl::StatusCode::kInvalidArgument);
  bad = {};
  bad.max_face_rms = -0.001;
  EXPECT_NE(std::string(Validate(bad).message()).find("-0.001"), std::string::npos);
}

}  // namespace
}  // namespace fitgrasp
