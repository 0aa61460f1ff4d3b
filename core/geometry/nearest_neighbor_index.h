#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace fitgrasp {

/// Which k-d tree implementation answers the queries. Both are exact; bench/ compares them
/// (BM_NearestNeighbor*) and the faster one is the default.
enum class NnBackend {
  kNanoflann,  ///< nanoflann (header-only, single-precision tree).
  kPclKdTree,  ///< PCL's KdTreeFLANN.
};

/// One nearest-neighbour answer: index into the indexed points and squared distance (m^2).
struct Neighbor {
  int index = -1;
  double distance_squared = 0.0;
};

/// An exact nearest-neighbour index over a fixed set of 3-D points, built once and then shared
/// read-only: every query method is const and thread-safe. Not copyable; movable.
class NearestNeighborIndex {
 public:
  /// Builds the tree over `points` (3xN, metres), which the index copies. N may be 0 (every query
  /// then returns index -1).
  explicit NearestNeighborIndex(const Eigen::Matrix3Xd& points,
                                NnBackend backend = NnBackend::kNanoflann);
  ~NearestNeighborIndex();
  NearestNeighborIndex(NearestNeighborIndex&&) noexcept;
  NearestNeighborIndex& operator=(NearestNeighborIndex&&) noexcept;
  NearestNeighborIndex(const NearestNeighborIndex&) = delete;
  NearestNeighborIndex& operator=(const NearestNeighborIndex&) = delete;

  /// The closest indexed point to `p`.
  Neighbor Nearest(const Eigen::Vector3d& p) const;

  /// The `k` closest points to `p`, nearest first (fewer when the index holds fewer).
  std::vector<Neighbor> KNearest(const Eigen::Vector3d& p, int k) const;

  /// All points within `radius` of `p`, nearest first; in no particular order with `sorted`
  /// false (faster where only the set counts: a median, a mean, a flood fill).
  std::vector<Neighbor> WithinRadius(const Eigen::Vector3d& p, double radius,
                                     bool sorted = true) const;

  int size() const { return size_; }
  NnBackend backend() const { return backend_; }

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  int size_ = 0;
  NnBackend backend_ = NnBackend::kNanoflann;
};

}  // namespace fitgrasp
