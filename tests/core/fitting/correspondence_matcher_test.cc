#include "core/fitting/correspondence_matcher.h"

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

// A one-level scene from explicit points (columns) and normals.
ScenePyramid Scene(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals) {
  PointCloud cloud;
  cloud.points = points;
  cloud.normals = normals;
  return *ScenePyramid::Build(cloud, {.levels = 1, .base_voxel = 0.001});
}

// Two facing walls of a slab 20 mm thick: x in [-10, 10] mm step 1 mm, at y = ±10 mm.
ScenePyramid SlabScene() {
  Eigen::Matrix3Xd p(3, 42), n(3, 42);
  for (int i = 0; i < 21; ++i) {
    p.col(i) << (i - 10) * 0.001, -0.01, 0.0;
    n.col(i) << 0.0, -1.0, 0.0;
    p.col(21 + i) << (i - 10) * 0.001, 0.01, 0.0;
    n.col(21 + i) << 0.0, 1.0, 0.0;
  }
  return Scene(p, n);
}

// Finger samples facing the slab walls from outside, `gap` metres away.
struct Fingers {
  Eigen::Matrix3Xd p, n;
  Eigen::VectorXd side;
};
Fingers FacingFingers(double gap, int per_finger) {
  Fingers f{Eigen::Matrix3Xd(3, 2 * per_finger), Eigen::Matrix3Xd(3, 2 * per_finger),
            Eigen::VectorXd(2 * per_finger)};
  for (int i = 0; i < 2 * per_finger; ++i) {
    const double s = i < per_finger ? -1.0 : 1.0;
    f.p.col(i) << ((i % per_finger) - per_finger / 2) * 0.002, s * (0.01 + gap), 0.0;
    f.n.col(i) << 0.0, -s, 0.0;
    f.side[i] = s;
  }
  return f;
}

TEST(CorrespondenceMatcherTest, FacingSamplesOnBothWallsAllSurvive) {
  const ScenePyramid scene = SlabScene();
  const Fingers f = FacingFingers(0.0005, 5);

  const Correspondences c = MatchCorrespondences(f.p, f.n, f.side, scene.level(0));

  EXPECT_EQ(c.status, MatchStatus::kOk);
  EXPECT_EQ(c.per_finger[0], 5);
  EXPECT_EQ(c.per_finger[1], 5);
}

TEST(CorrespondenceMatcherTest, DuplicateFilterKeepsOnlyTheClosestSample) {
  const ScenePyramid scene = SlabScene();
  Fingers f = FacingFingers(0.0005, 5);
  f.p.col(1) = f.p.col(0) + Eigen::Vector3d(0, -0.0003, 0);  // Same wall point, farther away.

  const Correspondences c = MatchCorrespondences(f.p, f.n, f.side, scene.level(0));

  EXPECT_EQ(c.per_finger[0], 4);
  for (int k = 0; k < c.size(); ++k) EXPECT_NE(c.sample_index[k], 1);
}

TEST(CorrespondenceMatcherTest, NormalFilterDropsSamplesThatDoNotFaceTheSurface) {
  const ScenePyramid scene = SlabScene();
  Fingers f = FacingFingers(0.0005, 5);
  f.n.col(2) = Eigen::Vector3d(0, 0, 1);  // 90° from the wall normal: not facing.

  const Correspondences c = MatchCorrespondences(f.p, f.n, f.side, scene.level(0));

  EXPECT_EQ(c.per_finger[0], 4);
}

TEST(CorrespondenceMatcherTest, DistanceGateIsPerFinger) {
  const ScenePyramid scene = SlabScene();
  Fingers f = FacingFingers(0.0005, 6);
  f.p.row(1).tail(6).array() += 0.008;  // The +y finger is 8.5 mm away: all its pairs are far.
  f.p(1, 0) -= 0.02;                    // One −y sample is an outlier for its own finger.

  const Correspondences c = MatchCorrespondences(f.p, f.n, f.side, scene.level(0));

  EXPECT_EQ(c.status, MatchStatus::kOk);
  EXPECT_EQ(c.per_finger[0], 5);  // The outlier is gated out ...
  EXPECT_EQ(c.per_finger[1], 6);  // ... the approaching finger keeps all its pairs.
}

TEST(CorrespondenceMatcherTest, BothFingersOnOneWallAreNotAntipodal) {
  const ScenePyramid scene = SlabScene();
  Fingers f = FacingFingers(0.0005, 5);
  f.p.row(1).array() = 0.0105;  // Every sample next to the +y wall ...
  f.n.row(1).array() = -1.0;    // ... and facing it.

  const Correspondences c = MatchCorrespondences(f.p, f.n, f.side, scene.level(0));

  EXPECT_NE(c.status, MatchStatus::kOk);
}

TEST(CorrespondenceMatcherTest, TooFewPairsIsReported) {
  const ScenePyramid scene = SlabScene();
  const Fingers f = FacingFingers(0.0005, 1);

  const Correspondences c = MatchCorrespondences(f.p, f.n, f.side, scene.level(0));

  EXPECT_EQ(c.status, MatchStatus::kTooFewPairs);
}

}  // namespace
}  // namespace fitgrasp
