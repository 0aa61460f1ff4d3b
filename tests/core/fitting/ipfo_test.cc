#include "core/fitting/ipfo.h"

#include <random>

#include <gtest/gtest.h>

#include "core/fitting/isf.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::Pose;

// Exact pairs: object points q with random normals n_q; finger samples are q and −n_q moved by
// X_err. IPFO must find the motion that undoes X_err.
Correspondences ExactPairs(const Eigen::Isometry3d& X_err, int n, uint64_t seed) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  Correspondences c;
  c.q.resize(3, n);
  c.n_q.resize(3, n);
  c.side.resize(n);
  for (int i = 0; i < n; ++i) {
    c.q.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.n_q.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    c.side[i] = i % 2 == 0 ? -1.0 : 1.0;
  }
  c.p = (X_err.linear() * c.q).colwise() + X_err.translation();
  c.n_f = -(X_err.linear() * c.n_q);
  return c;
}

TEST(IpfoTest, RecoversTheRigidOffsetOfExactPairs) {
  const Eigen::Isometry3d X_err = Pose({0.002, -0.001, 0.003}, {0.05, -0.08, 0.03});
  const Correspondences c = ExactPairs(X_err, 200, 1);

  const IpfoResult r = SolveIpfo(c, Eigen::Vector3d::UnitY(), 0.02, 0.01, 0.03,
                                 {.relative_tolerance = 1e-12, .optimize_width = false});

  const Eigen::Isometry3d residual = r.delta_X * X_err;
  EXPECT_LT(residual.translation().norm(), 1e-6);
  EXPECT_LT(Eigen::AngleAxisd(residual.linear()).angle(), 1e-5);
  EXPECT_LT(r.error, 1e-12);
}

// Pairs of a slab 2·half_thickness thick, fingers at ±half_width facing it.
Correspondences SlabPairs(double half_width, double half_thickness) {
  Correspondences c;
  c.p.resize(3, 8);
  c.n_f.resize(3, 8);
  c.q.resize(3, 8);
  c.n_q.resize(3, 8);
  c.side.resize(8);
  for (int i = 0; i < 8; ++i) {
    const double s = i < 4 ? -1.0 : 1.0;
    const double x = (i % 2) * 0.004, z = ((i / 2) % 2) * 0.004;
    c.p.col(i) << x, s * half_width, z;
    c.n_f.col(i) << 0, -s, 0;
    c.q.col(i) << x, s * half_thickness, z;
    c.n_q.col(i) << 0, s, 0;
    c.side[i] = s;
  }
  return c;
}

TEST(IpfoTest, FingerStepClosesTheJawOntoBothFaces) {
  const Correspondences c = SlabPairs(0.012, 0.010);

  const IpfoResult r = SolveIpfo(c, Eigen::Vector3d::UnitY(), 0.024, 0.01, 0.03);

  EXPECT_NEAR(r.delta_width, -0.004, 1e-9);
  EXPECT_LT(r.error, 1e-15);
}

TEST(IpfoTest, WidthNeverLeavesItsRange) {
  const Correspondences c = SlabPairs(0.012, 0.002);  // A 4 mm slab, d_min = 10 mm.

  const IpfoResult r = SolveIpfo(c, Eigen::Vector3d::UnitY(), 0.024, 0.01, 0.03);

  EXPECT_DOUBLE_EQ(0.024 + r.delta_width, 0.010);
}

TEST(IpfoTest, EveryRoundLowersOrKeepsTheError) {
  const Eigen::Isometry3d X_CO = Pose({0, 0, 0.5}, {0.2, 0.1, 0.3});
  const ScenePyramid scene =
      *ScenePyramid::Build(testing::SampleMesh(testing::CylinderAlongX(0.01, 0.08), 0.0005, X_CO));
  const GripperModel& g = testing::DefaultGripper();
  const Eigen::Isometry3d X = X_CO * Pose({0.002, 0.003, -0.002}, {0.1, 0.05, -0.08});
  const Eigen::Matrix3Xd p =
      (X.linear() * g.ContactPointsAtWidth(0, 0.02)).colwise() + X.translation();
  const Correspondences c = MatchCorrespondences(p, X.linear() * g.contact_samples(0).n_G,
                                                 g.contact_samples(0).side, scene.level(0));
  ASSERT_EQ(c.status, MatchStatus::kOk);

  double previous = FittingError(c, 0.1);
  for (int rounds = 1; rounds <= 12; ++rounds) {
    const IpfoResult r = SolveIpfo(c, X.linear().col(1), 0.02, 0.01, 0.03,
                                   {.relative_tolerance = 0.0, .max_rounds = rounds});
    EXPECT_LE(r.error, previous * (1.0 + 1e-12)) << "after " << rounds << " rounds";
    previous = r.error;
  }
}

}  // namespace
}  // namespace fitgrasp
