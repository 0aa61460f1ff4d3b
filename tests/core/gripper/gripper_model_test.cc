#include "core/gripper/gripper_model.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::DefaultGripper;
using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr double kTolerance = 1e-12;
constexpr absl::StatusCode kInvalid = absl::StatusCode::kInvalidArgument;

TEST(GripperModelTest, ContactPointsMoveEachFingerByHalfTheWidthChangeAlongY) {
  const GripperModel& gripper = DefaultGripper();
  const double d_ref = gripper.spec().reference_width;

  for (const double width : {gripper.min_width(), 0.0137, gripper.max_width()}) {
    for (int level = 0; level < gripper.num_levels(); ++level) {
      const ContactSamples& s = gripper.contact_samples(level);

      const Eigen::Matrix3Xd p = gripper.ContactPointsAtWidth(level, width);

      ASSERT_EQ(p.cols(), s.size());
      const Eigen::Matrix3Xd moved = p - s.p_GP;
      EXPECT_LT(moved.row(0).cwiseAbs().maxCoeff(), kTolerance);
      EXPECT_LT(moved.row(2).cwiseAbs().maxCoeff(), kTolerance);
      const Eigen::VectorXd expected_y = 0.5 * (width - d_ref) * s.side;
      EXPECT_LT((moved.row(1).transpose() - expected_y).cwiseAbs().maxCoeff(), kTolerance);
    }
  }
}

TEST(GripperModelTest, FingerOffsetAgreesWithContactPoints) {
  const GripperModel& gripper = DefaultGripper();
  const ContactSamples& s = gripper.contact_samples(0);

  const Eigen::Matrix3Xd p = gripper.ContactPointsAtWidth(0, 0.026);

  for (int i = 0; i < s.size(); ++i) {
    const int finger = s.side[i] < 0 ? 0 : 1;
    const Eigen::Vector3d expected =
        gripper.FingerOffset(finger, 0.026) * Eigen::Vector3d(s.p_GP.col(i));
    EXPECT_LT((p.col(i) - expected).norm(), kTolerance) << "sample " << i;
  }
  EXPECT_TRUE(gripper.FingerOffset(0, gripper.spec().reference_width)
                  .isApprox(Eigen::Isometry3d::Identity()));
}

TEST(GripperModelTest, ContactNormalsAreUnitAndPointIntoTheGrasp) {
  const GripperModel& gripper = DefaultGripper();

  for (int level = 0; level < gripper.num_levels(); ++level) {
    const ContactSamples& s = gripper.contact_samples(level);

    ASSERT_EQ(s.n_G.cols(), s.size());
    EXPECT_GT(s.count(-1), 0);
    EXPECT_GT(s.count(1), 0);
    EXPECT_EQ(s.count(-1) + s.count(1), s.size());
    for (int i = 0; i < s.size(); ++i) {
      EXPECT_NEAR(s.n_G.col(i).norm(), 1.0, 1e-9);
      EXPECT_GT(-s.side[i] * s.n_G(1, i), 0.0) << "level " << level << " sample " << i;
      EXPECT_GT(s.side[i] * s.p_GP(1, i), 0.0);  // A finger's samples lie on its own side.
    }
  }
}

TEST(GripperModelTest, PyramidLevelsKeepRoughlyHalfTheSamplesEach) {
  const GripperModel& gripper = DefaultGripper();
  ASSERT_EQ(gripper.num_levels(), 4);
  const double finest = gripper.contact_samples(0).size();

  for (int level = 1; level < gripper.num_levels(); ++level) {
    const double ratio = gripper.contact_samples(level).size() / finest;

    // Voxel edge v_l = v_0·2^(l/2) gives area/v_l^2 = 1/2^l of the samples on a large face; on
    // the 20 mm x 16 mm groove the partly covered border voxels add up to (1 + v/a)^2, about +60%
    // at level 3, so the band is [1/2, 2] times the nominal share.
    EXPECT_GT(ratio, 0.5 / std::pow(2.0, level)) << "level " << level;
    EXPECT_LT(ratio, 2.0 / std::pow(2.0, level)) << "level " << level;
    EXPECT_LT(gripper.contact_samples(level).size(), gripper.contact_samples(level - 1).size());
  }
}

TEST(GripperModelTest, CoarserLevelsKeepRealFinestSamples) {
  const GripperModel& gripper = DefaultGripper();
  const ContactSamples& finest = gripper.contact_samples(0);
  const ContactSamples& coarse = gripper.contact_samples(gripper.num_levels() - 1);

  for (int i = 0; i < coarse.size(); ++i) {
    const Eigen::Index nearest = [&] {
      Eigen::Index k = 0;
      (finest.p_GP.colwise() - coarse.p_GP.col(i)).colwise().squaredNorm().minCoeff(&k);
      return k;
    }();

    EXPECT_EQ(finest.p_GP.col(nearest), coarse.p_GP.col(i));
    EXPECT_EQ(finest.n_G.col(nearest), coarse.n_G.col(i));
    EXPECT_EQ(finest.side[nearest], coarse.side[i]);
  }
}

TEST(GripperModelTest, BodyMeshAtWidthMovesOnlyTheFingers) {
  const GripperModel& gripper = DefaultGripper();
  const GripperSpec& spec = gripper.spec();
  const TriangleMesh at_ref = gripper.BodyMeshAtWidth(spec.reference_width);

  const TriangleMesh open = gripper.BodyMeshAtWidth(spec.max_width);

  const double grow = spec.max_width - spec.reference_width;
  ASSERT_EQ(open.num_vertices(), at_ref.num_vertices());
  EXPECT_NEAR(SignedVolume(open), SignedVolume(at_ref), 1e-15);
  const int n0 = spec.fingers[0].body.num_vertices(), n1 = spec.fingers[1].body.num_vertices();
  const Eigen::Matrix3Xd delta = open.vertices - at_ref.vertices;
  EXPECT_LT((delta.leftCols(n0).row(1).array() + 0.5 * grow).abs().maxCoeff(), kTolerance);
  EXPECT_LT((delta.middleCols(n0, n1).row(1).array() - 0.5 * grow).abs().maxCoeff(), kTolerance);
  EXPECT_LT(delta.rightCols(delta.cols() - n0 - n1).cwiseAbs().maxCoeff(), kTolerance);
}

TEST(GripperModelTest, BodyMeshHoldsEveryPartWithItsVolume) {
  const GripperModel& gripper = DefaultGripper();
  const GripperSpec& spec = gripper.spec();
  double parts = SignedVolume(spec.fingers[0].body) + SignedVolume(spec.fingers[1].body);
  for (const GripperBox& b : spec.palm_boxes) parts += b.size.prod();
  for (const GripperCylinder& c : spec.wrist_cylinders) parts += SignedVolume(MeshOfCylinder(c));

  const TriangleMesh body = gripper.BodyMeshAtWidth(spec.initial_width);

  EXPECT_NEAR(SignedVolume(body), parts, 1e-9 * parts);
  const int triangles = spec.fingers[0].body.num_triangles() +
                        spec.fingers[1].body.num_triangles() +
                        12 * static_cast<int>(spec.palm_boxes.size()) +
                        4 * 24 * static_cast<int>(spec.wrist_cylinders.size());
  EXPECT_EQ(body.num_triangles(), triangles);
}

TEST(GripperModelTest, MeshOfBoxAndCylinderArePosedClosedSolids) {
  GripperBox box{.name = "b", .size = Eigen::Vector3d(0.02, 0.04, 0.01)};
  box.X_GB.translation() = Eigen::Vector3d(0, 0, -0.05);
  GripperCylinder cylinder{.name = "c", .radius = 0.01, .length = 0.03};
  cylinder.X_GC.linear() =
      Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();

  const TriangleMesh box_mesh = MeshOfBox(box);
  const TriangleMesh cylinder_mesh = MeshOfCylinder(cylinder, 32);

  EXPECT_NEAR(SignedVolume(box_mesh), box.size.prod(), 1e-15);
  EXPECT_NEAR(BoundingBox(box_mesh.vertices).Center().z(), -0.05, kTolerance);
  const double faceted = 16.0 * std::sin(2.0 * std::numbers::pi / 32) * 0.01 * 0.01 * 0.03;
  EXPECT_NEAR(SignedVolume(cylinder_mesh), faceted, 1e-9 * faceted);
  // The local z axis (the cylinder's) is G's -y after the rotation about x.
  EXPECT_NEAR(BoundingBox(cylinder_mesh.vertices).Extent().y(), 0.03, kTolerance);
}

// The default gripper's spec with `edit` applied, for the validation tests.
template <typename Edit>
GripperSpec EditedSpec(Edit edit) {
  GripperSpec spec = DefaultGripper().spec();
  edit(spec);
  return spec;
}

TEST(GripperModelTest, InvalidWidthRangesAreRejected) {
  const auto min_above_initial =
      GripperModel::Create(EditedSpec([](GripperSpec& s) { s.min_width = 0.025; }));

  EXPECT_THAT(min_above_initial, StatusIs(kInvalid, HasSubstr("min=0.025")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.min_width = 0.0; })),
              StatusIs(kInvalid, HasSubstr("width")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.max_width = 0.015; })),
              StatusIs(kInvalid, HasSubstr("max=0.015")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.max_width = NAN; })),
              StatusIs(kInvalid));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.max_width = 30.0; })),
              StatusIs(kInvalid, HasSubstr("millimetres")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.reference_width = -0.02; })),
              StatusIs(kInvalid, HasSubstr("width.reference")));
}

TEST(GripperModelTest, BadSamplingAndCollisionSettingsAreRejected) {
  const auto no_spacing =
      GripperModel::Create(EditedSpec([](GripperSpec& s) { s.contact_spacing = 0.0; }));

  EXPECT_THAT(no_spacing, StatusIs(kInvalid, HasSubstr("contact_spacing")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.contact_spacing = 0.05; })),
              StatusIs(kInvalid, HasSubstr("contact_spacing")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.contact_allowance = -1e-3; })),
              StatusIs(kInvalid, HasSubstr("contact_allowance")));
  EXPECT_THAT(GripperModel::Create(DefaultGripper().spec(), {.pyramid_levels = 0}),
              StatusIs(kInvalid, HasSubstr("pyramid_levels")));
  EXPECT_THAT(GripperModel::Create(DefaultGripper().spec(), {.pyramid_levels = 9}),
              StatusIs(kInvalid, HasSubstr("pyramid_levels")));
}

TEST(GripperModelTest, BadFingersAreRejectedNamingTheFinger) {
  const auto swapped = GripperModel::Create(
      EditedSpec([](GripperSpec& s) { std::swap(s.fingers[0], s.fingers[1]); }));

  EXPECT_THAT(swapped, StatusIs(kInvalid, HasSubstr("ordered")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.fingers[1].body = {}; })),
              StatusIs(kInvalid, HasSubstr("'right' has no body mesh")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) { s.fingers[0].contact = {}; })),
              StatusIs(kInvalid, HasSubstr("'left'")));
  EXPECT_THAT(GripperModel::Create(EditedSpec([](GripperSpec& s) {
                s.fingers[1].contact = FlipWinding(s.fingers[1].contact);
              })),
              StatusIs(kInvalid, HasSubstr("winding")));
}

TEST(GripperModelTest, ContactFacesTooSmallToSampleAreRejected) {
  const GripperSpec spec = EditedSpec([](GripperSpec& s) {
    s.fingers[1].contact = ScaleMesh(s.fingers[1].contact, 0.02);  // 0.4 mm wide.
  });

  const auto model = GripperModel::Create(spec);

  EXPECT_THAT(model, StatusIs(kInvalid, HasSubstr("too small")));
}

TEST(GripperModelTest, SamplingSeedChangesSamplesButNotTheirCount) {
  const GripperSpec& spec = DefaultGripper().spec();

  const auto a = GripperModel::Create(spec, {.sampling_seed = 1});
  const auto b = GripperModel::Create(spec, {.sampling_seed = 2});

  ASSERT_THAT(a, IsOk());
  ASSERT_THAT(b, IsOk());
  EXPECT_NEAR(a->contact_samples(0).size(), b->contact_samples(0).size(),
              0.1 * a->contact_samples(0).size());
  EXPECT_FALSE(a->contact_samples(0).size() == b->contact_samples(0).size() &&
               a->contact_samples(0).p_GP == b->contact_samples(0).p_GP);
}

}  // namespace
}  // namespace fitgrasp
