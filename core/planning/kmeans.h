#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace fitgrasp {

/// Result of KMeans: centres (3xK) and the cluster of every input point.
struct KMeansResult {
  Eigen::Matrix3Xd centers;
  std::vector<int> assignment;
  std::vector<int> sizes;
};

/// Lloyd's k-means with k-means++ initialisation on up to `max_points` evenly spread points
/// (then every point is assigned to its nearest centre). Deterministic for a given seed; K is
/// reduced to the number of points. Written here rather than OpenCV's cv::kmeans, whose
/// random state is a process-global RNG (not reproducible per request across threads).
KMeansResult KMeans(const Eigen::Matrix3Xd& points, int k, uint64_t seed, int iterations = 20,
                    int max_points = 4000);

}  // namespace fitgrasp
