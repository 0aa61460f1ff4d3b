#include "core/planning/baseline_explorer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

// How many of the first `n` seeds start on the approach line through a region's centre (the
// seed origin is its start point pushed along the approach).
int SeedsThroughACentre(bool sample_members, int n) {
  const auto scene = PlanningScene::Build(testing::ShaftOnTable(), std::nullopt, std::nullopt);
  EXPECT_TRUE(scene.ok()) << scene.status();
  BaselineExplorerOptions options;
  options.sample_members = sample_members;
  BaselineExplorer explorer(options);
  EXPECT_TRUE(explorer.Start(*scene, 0.02, 0.0045, 5).ok());
  int through = 0;
  for (const Seed& s : explorer.Propose(n)) {
    for (const Eigen::Vector3d& anchor : explorer.anchors()) {
      const Eigen::Vector3d offset = s.X_CG.translation() - anchor;
      if (offset.cross(s.X_CG.linear().col(2)).norm() < 5e-4) {
        ++through;
        break;
      }
    }
  }
  return through;
}

TEST(BaselineExplorerTest, LaterSeedsOfACentreStartAllOverItsCluster) {
  const int clusters = BaselineExplorerOptions{}.clusters;

  EXPECT_EQ(SeedsThroughACentre(false, 36), 36);  // The paper: always at the centres.
  EXPECT_LE(SeedsThroughACentre(true, 36), clusters + 3);
}

TEST(BaselineExplorerTest, TheFirstSeedOfEveryCentreIsAtTheCentre) {
  const auto scene = PlanningScene::Build(testing::ShaftOnTable(), std::nullopt, std::nullopt);
  ASSERT_TRUE(scene.ok()) << scene.status();
  BaselineExplorer explorer;
  ASSERT_TRUE(explorer.Start(*scene, 0.02, 0.0045, 5).ok());

  const std::vector<Seed> seeds = explorer.Propose(explorer.num_regions());

  ASSERT_EQ(static_cast<int>(seeds.size()), explorer.num_regions());
  for (const Seed& s : seeds) {
    const Eigen::Vector3d anchor = explorer.anchors()[static_cast<size_t>(s.region)];
    const Eigen::Vector3d offset = s.X_CG.translation() - anchor;
    // The origin lies on the approach line through the anchor.
    EXPECT_LT(offset.cross(s.X_CG.linear().col(2)).norm(), 1e-9) << "seed " << s.index;
  }
}

TEST(BaselineExplorerTest, CentringMovesAStartAcrossTheApproachToThePartsMiddle) {
  // The top of a 24 mm disc at z = 0.5 seen along +z, and a start point 8 mm off its middle.
  Eigen::Matrix3Xd disc(3, 0);
  for (double x = -0.012; x <= 0.012 + 1e-9; x += 0.001) {
    for (double y = -0.012; y <= 0.012 + 1e-9; y += 0.001) {
      if (std::hypot(x, y) > 0.012) continue;
      disc.conservativeResize(3, disc.cols() + 1);
      disc.col(disc.cols() - 1) = Eigen::Vector3d(x, y, 0.5);
    }
  }
  const Eigen::Vector3d start(0.008, 0.0, 0.5);
  const Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();

  const Eigen::Vector3d none = CentreAcrossApproach(disc, start, approach, 0.015, 0);
  const Eigen::Vector3d one = CentreAcrossApproach(disc, start, approach, 0.015, 1);
  const Eigen::Vector3d three = CentreAcrossApproach(disc, start, approach, 0.015, 3);

  EXPECT_TRUE(none.isApprox(start));
  EXPECT_LT(one.head<2>().norm(), 0.006);    // Each step moves toward the middle, ...
  EXPECT_LT(three.head<2>().norm(), 0.002);  // ... the radius then covering all of the disc.
  EXPECT_DOUBLE_EQ(three.z(), 0.5);          // Only across the approach axis.
}

}  // namespace
}  // namespace fitgrasp
