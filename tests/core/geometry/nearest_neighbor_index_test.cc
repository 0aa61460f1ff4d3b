#include "core/geometry/nearest_neighbor_index.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

// Both backends build single-precision trees. Float coordinates of |p| <= 0.15 m are off by up to
// 9e-9 m each, so a distance d <= 0.1 m between two rounded points is off by up to 3e-8 m and d^2
// by up to 2 * 0.1 * 3e-8 = 6e-9 m^2 (plus float arithmetic): 1e-8 m^2 bounds it.
constexpr double kDistanceSquaredTolerance = 1e-8;  // m^2
constexpr int kCloudSize = 5000;
constexpr int kQueries = 200;

Eigen::Matrix3Xd RandomCloud(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-0.1, 0.1);
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) points.col(i) << coordinate(rng), coordinate(rng), coordinate(rng);
  return points;
}

// Half the queries are indexed points (distance 0), half lie anywhere in and around the cloud.
std::vector<Eigen::Vector3d> Queries(const Eigen::Matrix3Xd& points, std::mt19937& rng) {
  std::uniform_int_distribution<int> pick(0, static_cast<int>(points.cols()) - 1);
  std::uniform_real_distribution<double> coordinate(-0.15, 0.15);
  std::vector<Eigen::Vector3d> queries;
  for (int q = 0; q < kQueries; ++q) {
    if (q % 2 == 0) {
      queries.emplace_back(points.col(pick(rng)));
    } else {
      queries.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    }
  }
  return queries;
}

// The oracle: every indexed point's squared distance to `p`, sorted ascending.
std::vector<Neighbor> BruteForce(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& p) {
  std::vector<Neighbor> all;
  for (int i = 0; i < points.cols(); ++i) all.push_back({i, (points.col(i) - p).squaredNorm()});
  std::sort(all.begin(), all.end(), [](const Neighbor& a, const Neighbor& b) {
    return a.distance_squared < b.distance_squared;
  });
  return all;
}

double TrueDistanceSquared(const Eigen::Matrix3Xd& points, const Neighbor& n,
                           const Eigen::Vector3d& p) {
  return (points.col(n.index) - p).squaredNorm();
}

class NearestNeighborIndexTest : public ::testing::TestWithParam<NnBackend> {};

std::string BackendName(const ::testing::TestParamInfo<NnBackend>& info) {
  return info.param == NnBackend::kNanoflann ? "Nanoflann" : "PclKdTree";
}

INSTANTIATE_TEST_SUITE_P(Backends, NearestNeighborIndexTest,
                         ::testing::Values(NnBackend::kNanoflann, NnBackend::kPclKdTree),
                         BackendName);

TEST_P(NearestNeighborIndexTest, NearestMatchesBruteForce) {
  std::mt19937 rng(1);
  const Eigen::Matrix3Xd points = RandomCloud(kCloudSize, rng);
  const NearestNeighborIndex index(points, GetParam());

  for (const Eigen::Vector3d& p : Queries(points, rng)) {
    const Neighbor found = index.Nearest(p);

    const Neighbor expected = BruteForce(points, p).front();
    ASSERT_GE(found.index, 0);
    ASSERT_LT(found.index, kCloudSize);
    // Ties may pick another index: the found point must be as near as the true nearest one.
    EXPECT_NEAR(TrueDistanceSquared(points, found, p), expected.distance_squared,
                kDistanceSquaredTolerance);
    EXPECT_NEAR(found.distance_squared, expected.distance_squared, kDistanceSquaredTolerance);
  }
  EXPECT_EQ(index.size(), kCloudSize);
  EXPECT_EQ(index.backend(), GetParam());
}

TEST_P(NearestNeighborIndexTest, KNearestMatchesBruteForceNearestFirst) {
  constexpr int kK = 12;
  std::mt19937 rng(2);
  const Eigen::Matrix3Xd points = RandomCloud(kCloudSize, rng);
  const NearestNeighborIndex index(points, GetParam());

  for (const Eigen::Vector3d& p : Queries(points, rng)) {
    const std::vector<Neighbor> found = index.KNearest(p, kK);

    const std::vector<Neighbor> expected = BruteForce(points, p);
    ASSERT_EQ(found.size(), static_cast<size_t>(kK));
    for (int i = 0; i < kK; ++i) {
      EXPECT_NEAR(found[i].distance_squared, expected[i].distance_squared,
                  kDistanceSquaredTolerance);
      EXPECT_NEAR(TrueDistanceSquared(points, found[i], p), expected[i].distance_squared,
                  kDistanceSquaredTolerance);
      if (i > 0) {
        EXPECT_LE(found[i - 1].distance_squared, found[i].distance_squared);
      }
    }
  }
}

// Sorted indices of the oracle's points with squared distance to `p` below `bound`.
std::vector<int> Within(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& p, double bound) {
  std::vector<int> inside;
  for (const Neighbor& n : BruteForce(points, p)) {
    if (n.distance_squared < bound) inside.push_back(n.index);
  }
  std::sort(inside.begin(), inside.end());
  return inside;
}

TEST_P(NearestNeighborIndexTest, WithinRadiusMatchesBruteForceNearestFirst) {
  constexpr double kRadius = 0.015;
  std::mt19937 rng(3);
  const Eigen::Matrix3Xd points = RandomCloud(kCloudSize, rng);
  const NearestNeighborIndex index(points, GetParam());

  for (const Eigen::Vector3d& p : Queries(points, rng)) {
    const std::vector<Neighbor> found = index.WithinRadius(p, kRadius);

    std::vector<int> found_indices;
    for (size_t i = 0; i < found.size(); ++i) {
      found_indices.push_back(found[i].index);
      if (i > 0) {
        EXPECT_LE(found[i - 1].distance_squared, found[i].distance_squared);
      }
    }
    std::sort(found_indices.begin(), found_indices.end());
    // Points within rounding of the sphere may go either way; all others must match.
    const double r2 = kRadius * kRadius;
    const std::vector<int> inside = Within(points, p, r2 - kDistanceSquaredTolerance);
    EXPECT_TRUE(
        std::includes(found_indices.begin(), found_indices.end(), inside.begin(), inside.end()));
    EXPECT_LE(found_indices.size(), Within(points, p, r2 + kDistanceSquaredTolerance).size());
  }
}

TEST_P(NearestNeighborIndexTest, UnsortedWithinRadiusFindsTheSameSet) {
  constexpr double kRadius = 0.015;
  std::mt19937 rng(5);
  const Eigen::Matrix3Xd points = RandomCloud(kCloudSize, rng);
  const NearestNeighborIndex index(points, GetParam());
  for (const Eigen::Vector3d& p : Queries(points, rng)) {
    auto indices = [](const std::vector<Neighbor>& found) {
      std::vector<std::pair<int, double>> v;
      for (const Neighbor& n : found) v.push_back({n.index, n.distance_squared});
      std::sort(v.begin(), v.end());
      return v;
    };
    EXPECT_EQ(indices(index.WithinRadius(p, kRadius, /*sorted=*/false)),
              indices(index.WithinRadius(p, kRadius)));
  }
}

TEST_P(NearestNeighborIndexTest, KLargerThanSizeReturnsAllPointsNearestFirst) {
  const Eigen::Matrix3Xd points = (Eigen::Matrix3Xd(3, 3) << 0, 1, 3, 0, 0, 0, 0, 0, 0).finished();
  const NearestNeighborIndex index(points, GetParam());

  const std::vector<Neighbor> found = index.KNearest(Eigen::Vector3d(2.9, 0, 0), 10);

  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].index, 2);
  EXPECT_EQ(found[1].index, 1);
  EXPECT_EQ(found[2].index, 0);
  EXPECT_NEAR(found[2].distance_squared, 2.9 * 2.9, 1e-5);
}

TEST_P(NearestNeighborIndexTest, EmptyIndexAnswersNothing) {
  const NearestNeighborIndex index(Eigen::Matrix3Xd(3, 0), GetParam());

  const Neighbor nearest = index.Nearest(Eigen::Vector3d::Zero());

  EXPECT_EQ(index.size(), 0);
  EXPECT_EQ(nearest.index, -1);
  EXPECT_TRUE(index.KNearest(Eigen::Vector3d::Zero(), 5).empty());
  EXPECT_TRUE(index.WithinRadius(Eigen::Vector3d::Zero(), 1.0).empty());
}

TEST_P(NearestNeighborIndexTest, NonPositiveKAndTinyRadiusAnswerNothing) {
  std::mt19937 rng(4);
  const Eigen::Matrix3Xd points = RandomCloud(100, rng);
  const NearestNeighborIndex index(points, GetParam());
  const Eigen::Vector3d off_cloud(1.0, 1.0, 1.0);

  const std::vector<Neighbor> none = index.KNearest(off_cloud, 0);

  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(index.WithinRadius(off_cloud, 0.01).empty());
}

TEST_P(NearestNeighborIndexTest, MovedIndexKeepsAnswering) {
  std::mt19937 rng(5);
  const Eigen::Matrix3Xd points = RandomCloud(500, rng);
  NearestNeighborIndex original(points, GetParam());
  const Eigen::Vector3d p = points.col(42);

  const NearestNeighborIndex moved(std::move(original));

  EXPECT_EQ(moved.size(), 500);
  EXPECT_EQ(moved.Nearest(p).index, 42);
}

TEST_P(NearestNeighborIndexTest, ConcurrentQueriesAgreeWithSerialOnes) {
  std::mt19937 rng(6);
  const Eigen::Matrix3Xd points = RandomCloud(kCloudSize, rng);
  const NearestNeighborIndex index(points, GetParam());
  const std::vector<Eigen::Vector3d> queries = Queries(points, rng);
  std::vector<int> serial;
  for (const Eigen::Vector3d& p : queries) serial.push_back(index.KNearest(p, 4).back().index);

  std::vector<int> first(queries.size()), second(queries.size());
  auto run = [&](std::vector<int>* out) {
    for (size_t q = 0; q < queries.size(); ++q)
      (*out)[q] = index.KNearest(queries[q], 4).back().index;
  };
  std::thread a(run, &first);
  std::thread b(run, &second);
  a.join();
  b.join();

  EXPECT_EQ(first, serial);
  EXPECT_EQ(second, serial);
}

}  // namespace
}  // namespace fitgrasp
