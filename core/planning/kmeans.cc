#include "core/planning/kmeans.h"

#include <algorithm>
#include <limits>
#include <random>

namespace fitgrasp {
namespace {

int Nearest(const Eigen::Matrix3Xd& centers, const Eigen::Vector3d& p) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < centers.cols(); ++c) {
    const double d = (centers.col(c) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(c);
    }
  }
  return best;
}

}  // namespace

KMeansResult KMeans(const Eigen::Matrix3Xd& points, int k, uint64_t seed, int iterations,
                    int max_points) {
  KMeansResult result;
  const int n = static_cast<int>(points.cols());
  k = std::min(k, n);
  if (k <= 0) return result;
  // Evenly spread subsample for the iterations.
  const int m = std::min(n, std::max(k, max_points));
  Eigen::Matrix3Xd sample(3, m);
  for (int i = 0; i < m; ++i)
    sample.col(i) = points.col(static_cast<Eigen::Index>(int64_t{i} * n / m));
  // k-means++ initialisation.
  std::mt19937_64 rng(seed);
  Eigen::Matrix3Xd centers(3, k);
  centers.col(0) = sample.col(std::uniform_int_distribution<int>(0, m - 1)(rng));
  std::vector<double> d2(static_cast<size_t>(m), std::numeric_limits<double>::infinity());
  for (int c = 1; c < k; ++c) {
    double total = 0.0;
    for (int i = 0; i < m; ++i) {
      d2[static_cast<size_t>(i)] =
          std::min(d2[static_cast<size_t>(i)], (sample.col(i) - centers.col(c - 1)).squaredNorm());
      total += d2[static_cast<size_t>(i)];
    }
    double r = std::uniform_real_distribution<double>(0.0, total)(rng);
    int pick = m - 1;
    for (int i = 0; i < m; ++i) {
      r -= d2[static_cast<size_t>(i)];
      if (r <= 0.0) {
        pick = i;
        break;
      }
    }
    centers.col(c) = sample.col(pick);
  }
  // Lloyd iterations.
  std::vector<int> label(static_cast<size_t>(m), 0);
  for (int it = 0; it < iterations; ++it) {
    bool changed = false;
    for (int i = 0; i < m; ++i) {
      const int c = Nearest(centers, sample.col(i));
      changed |= c != label[static_cast<size_t>(i)];
      label[static_cast<size_t>(i)] = c;
    }
    Eigen::Matrix3Xd sum = Eigen::Matrix3Xd::Zero(3, k);
    std::vector<int> count(static_cast<size_t>(k), 0);
    for (int i = 0; i < m; ++i) {
      sum.col(label[static_cast<size_t>(i)]) += sample.col(i);
      ++count[static_cast<size_t>(label[static_cast<size_t>(i)])];
    }
    for (int c = 0; c < k; ++c) {
      if (count[static_cast<size_t>(c)] > 0)
        centers.col(c) = sum.col(c) / count[static_cast<size_t>(c)];
    }
    if (!changed && it > 0) break;
  }
  result.centers = centers;
  result.assignment.resize(static_cast<size_t>(n));
  result.sizes.assign(static_cast<size_t>(k), 0);
  for (int i = 0; i < n; ++i) {
    const int c = Nearest(centers, points.col(i));
    result.assignment[static_cast<size_t>(i)] = c;
    ++result.sizes[static_cast<size_t>(c)];
  }
  return result;
}

}  // namespace fitgrasp
