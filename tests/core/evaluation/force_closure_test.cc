#include "core/evaluation/force_closure.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

constexpr double kTorqueLength = 0.02;  // m

// Two square patches (k x k points, side `side`) pressing on a body from ±y. Each patch's
// outward normal is tilted by `tilt` (rad) toward +z, as on the faces of a wedge whose apex
// points up: tilt > atan(mu) lets it squeeze out.
struct Contacts {
  Eigen::Matrix3Xd p;
  Eigen::Matrix3Xd n;
};
Contacts WedgePatches(double tilt, double side = 0.01, int k = 3) {
  Contacts c{Eigen::Matrix3Xd(3, 2 * k * k), Eigen::Matrix3Xd(3, 2 * k * k)};
  int col = 0;
  for (int s : {-1, 1}) {
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        const double u = side * (i / (k - 1.0) - 0.5);
        const double v = side * (j / (k - 1.0) - 0.5);
        // The face through (0, s·0.01, 0) spanned by x and its in-plane direction.
        const Eigen::Vector3d normal(0.0, s * std::cos(tilt), std::sin(tilt));
        const Eigen::Vector3d along(0.0, -s * std::sin(tilt), std::cos(tilt));
        c.p.col(col) =
            Eigen::Vector3d(0.0, s * 0.01, 0.0) + u * Eigen::Vector3d::UnitX() + v * along;
        c.n.col(col) = normal;
        ++col;
      }
    }
  }
  return c;
}

TEST(ForceClosureTest, AntipodalPatchesHold) {
  const Contacts c = WedgePatches(0.0);

  const auto result = EvaluateForceClosure(c.p, c.n, Eigen::Vector3d::Zero(), kTorqueLength);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_TRUE(result->force_closure);
  EXPECT_GT(result->epsilon, 0.01);
  EXPECT_EQ(result->rank, 6);
}

TEST(ForceClosureTest, VerdictFlipsAtTheFrictionAngle) {
  const double mu = 0.4;
  const double friction_angle = std::atan(mu);

  for (double margin : {-0.1, -0.03, 0.03, 0.1}) {
    const Contacts c = WedgePatches(friction_angle + margin);
    const auto result = EvaluateForceClosure(c.p, c.n, Eigen::Vector3d::Zero(), kTorqueLength,
                                             {.friction_coefficient = mu});

    ASSERT_TRUE(result.ok()) << result.status();
    EXPECT_EQ(result->force_closure, margin < 0.0) << "tilt - atan(mu) = " << margin;
  }
}

TEST(ForceClosureTest, MoreFrictionGivesMoreMargin) {
  const Contacts c = WedgePatches(0.1);

  const auto low = EvaluateForceClosure(c.p, c.n, Eigen::Vector3d::Zero(), kTorqueLength,
                                        {.friction_coefficient = 0.3});
  const auto high = EvaluateForceClosure(c.p, c.n, Eigen::Vector3d::Zero(), kTorqueLength,
                                         {.friction_coefficient = 0.8});

  ASSERT_TRUE(low.ok()) << low.status();
  ASSERT_TRUE(high.ok()) << high.status();
  EXPECT_GT(high->epsilon, low->epsilon);
}

TEST(ForceClosureTest, OneSidedContactsNeverHold) {
  Contacts c = WedgePatches(0.0);
  c.p = c.p.leftCols(9).eval();  // Only the −y patch.
  c.n = c.n.leftCols(9).eval();

  const auto result = EvaluateForceClosure(c.p, c.n, Eigen::Vector3d::Zero(), kTorqueLength);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_FALSE(result->force_closure);
  EXPECT_EQ(result->epsilon, 0.0);
}

TEST(ForceClosureTest, FrictionlessPointPairIsDegenerate) {
  const Eigen::Matrix3Xd p = (Eigen::Matrix3Xd(3, 2) << 0, 0, -0.01, 0.01, 0, 0).finished();
  const Eigen::Matrix3Xd n = (Eigen::Matrix3Xd(3, 2) << 0, 0, -1, 1, 0, 0).finished();

  const auto result = EvaluateForceClosure(p, n, Eigen::Vector3d::Zero(), kTorqueLength,
                                           {.friction_coefficient = 0.0, .cone_edges = 4});

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_FALSE(result->force_closure);
  EXPECT_LT(result->rank, 6);
}

TEST(ForceClosureTest, RejectsBadInput) {
  const Contacts c = WedgePatches(0.0);

  const auto sizes = EvaluateForceClosure(c.p, c.n.leftCols(3), Eigen::Vector3d::Zero(), 0.02);
  const auto length = EvaluateForceClosure(c.p, c.n, Eigen::Vector3d::Zero(), 0.0);
  const auto mu =
      EvaluateForceClosure(c.p, c.n, Eigen::Vector3d::Zero(), 0.02, {.friction_coefficient = -1.0});

  EXPECT_EQ(sizes.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(length.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(mu.status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace fitgrasp
