#include "core/evaluation/grasp_evaluator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/evaluation/synthetic_scene.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::BoxObject;
using ::testing::Contains;
using testing::CylinderObject;
using testing::DefaultGripper;
using ::testing::Field;
using ::testing::StartsWith;
using testing::TopDownGrasp;

constexpr double kGrooveRadius = 0.010;  // Both grippers' fingertip grooves.
constexpr double kAreaTolerance = 0.05;  // Relative.

// Most tests use a fixed test gripper (its groove shape is spelled out in synthetic_scene.h) so
// they do not move when grippers/default is redesigned.
const GripperModel& TestGripper() { return testing::SymmetricGroovedGripper(); }

// A 20 mm shaft along x lying on two blocks at its ends, a box beside it (+y), a tall box
// further off (−y). Object ids: 1 shaft, 2/3 blocks, 4 side box, 5 tall box.
std::vector<testing::SyntheticObject> ShaftOnBlocks() {
  return {CylinderObject("shaft", kGrooveRadius, 0.080, {0.0, 0.0, 0.040}),
          BoxObject("block_left", {0.010, 0.016, 0.030}, {-0.035, 0.0, 0.015}),
          BoxObject("block_right", {0.010, 0.016, 0.030}, {0.035, 0.0, 0.015}),
          BoxObject("side_box", {0.030, 0.018, 0.050}, {0.025, 0.021, 0.025}),
          BoxObject("tall_box", {0.016, 0.018, 0.060}, {0.020, -0.051, 0.030})};
}

GroundTruthScene LoadScene(const std::vector<testing::SyntheticObject>& objects) {
  const auto folder = testing::FreshTempDir("scene");
  testing::WriteSyntheticScene(folder, objects);
  return *GroundTruthScene::Load(folder.string());
}

GraspVerdict Evaluate(const GroundTruthScene& scene, const Eigen::Isometry3d& X_WG, double width,
                      const GraspEvaluationOptions& options = {},
                      const GripperModel& gripper = TestGripper()) {
  const auto evaluator = GraspEvaluator::Create(gripper, options);
  const auto verdict = evaluator->EvaluateInWorld(scene, X_WG, width);
  EXPECT_TRUE(verdict.ok()) << verdict.status();
  return verdict.ok() ? *verdict : GraspVerdict{};
}

TEST(GraspEvaluatorTest, AcceptsTheDefaultGrippersGroovesOnTheShaft) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());
  // A 20 mm cylinder on G's x axis sits in the default grooves at width 0.020; the contact
  // faces may extend beyond the groove (pads), so most but not all of them touch.
  const double face_area = SurfaceArea(DefaultGripper().spec().fingers[0].contact);

  const GraspVerdict v =
      Evaluate(scene, TopDownGrasp({-0.01, 0.0, 0.04}), 0.020, {}, DefaultGripper());

  EXPECT_TRUE(v.success) << v.reason;
  EXPECT_EQ(v.object, "object_1");
  EXPECT_GT(v.contact_area[0], 0.5 * face_area);
  EXPECT_LT(v.contact_area[0], (1.0 + kAreaTolerance) * face_area);
  EXPECT_GT(v.contact_area[1], 0.5 * face_area);
  EXPECT_LT(v.fit_error, 0.5e-3);
  EXPECT_GT(v.epsilon, 0.0);
}

TEST(GraspEvaluatorTest, TestGrippersGroovesCoverTheirWholeArcOnTheShaft) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());
  const double arc_area = 2.0 * std::acos(0.7) * kGrooveRadius * 0.020;  // ±45.57°, 20 mm.

  const GraspVerdict v = Evaluate(scene, TopDownGrasp({-0.01, 0.0, 0.04}), 0.020);

  EXPECT_TRUE(v.success) << v.reason;
  EXPECT_NEAR(v.contact_area[0], arc_area, kAreaTolerance * arc_area);
  EXPECT_NEAR(v.contact_area[1], arc_area, kAreaTolerance * arc_area);
}

TEST(GraspEvaluatorTest, RejectsThePalmThroughTheShaft) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  // Approach along +x, jaws along y.
  X_WG.linear() << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  X_WG.translation() = Eigen::Vector3d(0.10, 0.0, 0.04);

  const GraspVerdict v = Evaluate(scene, X_WG, 0.030);

  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.reason, "collision:palm:object_1");
  EXPECT_THAT(v.hits, Contains(Field(&CollisionHit::part, "wrist:adapter")));
}

TEST(GraspEvaluatorTest, RejectsAFingerThroughTheNeighbour) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());

  const GraspVerdict v = Evaluate(scene, TopDownGrasp({0.025, 0.0, 0.04}), 0.020);

  EXPECT_FALSE(v.success);
  EXPECT_THAT(v.reason, StartsWith("collision:finger:"));
  EXPECT_THAT(v.hits, Contains(Field(&CollisionHit::obstacle, "object_4")));
  EXPECT_FALSE(v.collision_free);
}

TEST(GraspEvaluatorTest, RejectsOneFingerOnTheTallBox) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());

  const GraspVerdict v = Evaluate(scene, TopDownGrasp({0.02, -0.048, 0.05}), 0.030);

  EXPECT_EQ(v.reason, "one_finger_contact");
  EXPECT_TRUE(v.collision_free);
  EXPECT_TRUE(v.approach_free);
  EXPECT_EQ(v.finger_object[1], "object_5");
  EXPECT_EQ(v.finger_object[0], "");
}

TEST(GraspEvaluatorTest, GroovesCannotSlideOntoTheShaftUnopened) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());

  // The grooves wrap past the shaft's equator: approached at the final width, the lips hit it.
  const GraspVerdict v =
      Evaluate(scene, TopDownGrasp({-0.01, 0.0, 0.04}), 0.020, {.approach_opening = 0.0});

  EXPECT_TRUE(v.collision_free);
  EXPECT_EQ(v.reason, "approach_collision:finger:object_1");
  EXPECT_DOUBLE_EQ(v.approach_width, 0.020);
}

TEST(GraspEvaluatorTest, ReportsHowDeepATooNarrowFitSinksIn) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());

  // Groove bottoms 8.5 mm from the axis of a 10 mm-radius shaft: 1.5 mm into it.
  const GraspVerdict v = Evaluate(scene, TopDownGrasp({-0.01, 0.0, 0.04}), 0.017);

  EXPECT_EQ(v.reason, "collision:finger:object_1");
  EXPECT_NEAR(v.penetration, 0.0015, 1e-4);
  EXPECT_EQ(v.object, "object_1");  // Contact is still measured.
}

TEST(GraspEvaluatorTest, SolidsWhollyInsideOneAnotherCollide) {
  // No surfaces cross: a block swallowing the whole gripper, a 2 mm cube inside a finger.
  const GroundTruthScene block = LoadScene({BoxObject("block", {0.2, 0.15, 0.2}, {0, 0, 0.1})});
  const GroundTruthScene speck =
      LoadScene({BoxObject("speck", {0.002, 0.002, 0.002}, {0.0, -0.0115, 0.06})});

  const GraspVerdict buried = Evaluate(block, TopDownGrasp({0.0, 0.0, 0.03}), 0.020);
  const GraspVerdict pierced = Evaluate(speck, TopDownGrasp({0.0, 0.0, 0.04}), 0.020);

  EXPECT_EQ(buried.reason, "collision:finger:object_1");
  EXPECT_EQ(std::count_if(buried.hits.begin(), buried.hits.end(),
                          [](const CollisionHit& h) { return h.phase == CollisionPhase::kGrasp; }),
            4);  // Both fingers, the palm and the wrist.
  EXPECT_EQ(pierced.reason, "collision:finger:object_1");
}

TEST(GraspEvaluatorTest, RejectsAWidthOutsideTheStroke) {
  const GroundTruthScene scene = LoadScene(ShaftOnBlocks());

  const GraspVerdict v = Evaluate(scene, TopDownGrasp({-0.01, 0.0, 0.04}), 0.035);

  EXPECT_EQ(v.reason, "width_out_of_range");
}

// A 20 mm shaft along y in the middle of the bin, grasped from the side with the retreat
// toward the +x wall (inner face at x = 0.15): the wrist end sits at x = 0.115.
Eigen::Isometry3d SideGraspTowardWall() {
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;  // x_G = y_W, y_G = -z_W, z_G = -x_W.
  X_WG.translation() = Eigen::Vector3d(0.0, 0.0, 0.04);
  return X_WG;
}

TEST(GraspEvaluatorTest, RejectsAnApproachThroughTheBinWall) {
  testing::SyntheticObject shaft = CylinderObject("shaft_y", kGrooveRadius, 0.06, {0, 0, 0.04});
  shaft.X_WO.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const GroundTruthScene scene = LoadScene({shaft});

  const GraspVerdict full = Evaluate(scene, SideGraspTowardWall(), 0.020);
  const GraspVerdict short_approach =
      Evaluate(scene, SideGraspTowardWall(), 0.020, {.approach_distance = 0.03});

  EXPECT_TRUE(full.collision_free);
  EXPECT_EQ(full.reason, "approach_collision:wrist:bin");
  EXPECT_TRUE(short_approach.success) << short_approach.reason;
}

// A 12 mm rod held off-centre in the grooves: each groove touches it along one line whose
// normal makes `angle` with the jaw axis (tilted toward +z_G). Friction holds it iff
// tan(angle) < mu.
GraspVerdict OffCentreRod(double angle, double mu) {
  constexpr double kRodRadius = 0.006;
  const double offset = kGrooveRadius - kRodRadius;  // Groove axis to rod axis.
  const double width = 0.020 - 2.0 * offset * std::cos(angle);
  const double z_rod_G = offset * std::sin(angle);
  const GroundTruthScene scene = LoadScene({CylinderObject("rod", kRodRadius, 0.06, {0, 0, 0.04})});
  return Evaluate(scene, TopDownGrasp({0.0, 0.0, 0.04 + z_rod_G}), width,
                  {.friction_coefficient = mu});
}

TEST(GraspEvaluatorTest, RejectsASlippingGraspBeyondTheFrictionAngle) {
  const GraspVerdict v = OffCentreRod(40.0 * M_PI / 180.0, 0.4);  // atan(0.4) = 21.8°.

  EXPECT_EQ(v.reason, "no_force_closure");
  EXPECT_EQ(v.object, "object_1");
  EXPECT_GT(v.contact_area[0], 0.0);
  EXPECT_FALSE(v.force_closure);
}

TEST(GraspEvaluatorTest, HoldsTheOffCentreRodWithinTheFrictionAngle) {
  const GraspVerdict shallow = OffCentreRod(10.0 * M_PI / 180.0, 0.4);
  const GraspVerdict grippy = OffCentreRod(40.0 * M_PI / 180.0, 1.0);  // atan(1) = 45°.

  EXPECT_TRUE(shallow.success) << shallow.reason;
  EXPECT_TRUE(grippy.success) << grippy.reason;
}

TEST(GraspEvaluatorTest, RejectsFingersOnTwoDifferentBoxes) {
  const GroundTruthScene scene =
      LoadScene({BoxObject("box_a", {0.02, 0.008, 0.05}, {0.0, 0.006, 0.025}),
                 BoxObject("box_b", {0.02, 0.008, 0.05}, {0.0, -0.006, 0.025})});

  const GraspVerdict v = Evaluate(scene, TopDownGrasp({0.0, 0.0, 0.045}), 0.026);

  EXPECT_EQ(v.reason, "different_objects");
  EXPECT_EQ(v.finger_object[0], "object_1");
  EXPECT_EQ(v.finger_object[1], "object_2");
}

TEST(GraspEvaluatorTest, PlannedGraspInTheCameraFrameMatchesTheWorldOne) {
  const auto folder = testing::FreshTempDir("scene");
  testing::WriteSyntheticScene(folder, ShaftOnBlocks());
  const GroundTruthScene scene = *GroundTruthScene::Load(folder.string());
  const Eigen::Isometry3d X_WG = TopDownGrasp({-0.01, 0.0, 0.04});
  const auto grasps = ParseGraspLines(testing::GraspLine(scene.description(), X_WG, 0.02), "g");
  ASSERT_TRUE(grasps.ok()) << grasps.status();

  const auto v = GraspEvaluator::Create(TestGripper())->Evaluate(scene, grasps->front());

  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_TRUE(v->success) << v->reason;
  EXPECT_NEAR((v->X_WG.translation() - X_WG.translation()).norm(), 0.0, 1e-8);
}

TEST(GraspEvaluatorTest, RejectsBadOptions) {
  const auto evaluator = GraspEvaluator::Create(TestGripper(), {.sweep_step = 0.0});

  EXPECT_EQ(evaluator.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(evaluator.status().message(), ::testing::HasSubstr("sweep_step"));
}

}  // namespace
}  // namespace fitgrasp
