#include "core/geometry/nearest_neighbor_index.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <utility>

#include <nanoflann.hpp>

namespace fitgrasp {
namespace {

// nanoflann dataset adaptor over a 3xN float matrix (columns are points).
struct FloatCloudAdaptor {
  Eigen::Matrix3Xf points;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(points.cols()); }
  float kdtree_get_pt(size_t idx, size_t dim) const {
    return points(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(idx));
  }
  template <class Box>
  bool kdtree_get_bbox(Box& /*bb*/) const {
    return false;
  }
};

using NanoTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, FloatCloudAdaptor, float, uint32_t>, FloatCloudAdaptor, 3,
    uint32_t>;

}  // namespace

class NearestNeighborIndex::Impl {
 public:
  Impl(const Eigen::Matrix3Xd& points, NnBackend backend) : backend_(backend) {
    if (backend_ == NnBackend::kNanoflann) {
      data_.points = points.cast<float>();
      nano_ = std::make_unique<NanoTree>(3, data_, nanoflann::KDTreeSingleIndexAdaptorParams(12));
      nano_->buildIndex();
    } else {
      auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      cloud->resize(static_cast<size_t>(points.cols()));
      for (Eigen::Index i = 0; i < points.cols(); ++i) {
        (*cloud)[static_cast<size_t>(i)].getVector3fMap() = points.col(i).cast<float>();
      }
      pcl_.setSortedResults(true);
      pcl_.setInputCloud(cloud);
    }
  }

  std::vector<Neighbor> KNearest(const Eigen::Vector3d& p, int k) const {
    std::vector<Neighbor> out;
    if (k <= 0) return out;
    const Eigen::Vector3f q = p.cast<float>();
    if (backend_ == NnBackend::kNanoflann) {
      std::vector<uint32_t> idx(static_cast<size_t>(k));
      std::vector<float> d2(static_cast<size_t>(k));
      const size_t found =
          nano_->knnSearch(q.data(), static_cast<size_t>(k), idx.data(), d2.data());
      out.reserve(found);
      for (size_t i = 0; i < found; ++i) out.push_back({static_cast<int>(idx[i]), d2[i]});
    } else {
      pcl::Indices idx;
      std::vector<float> d2;
      pcl::PointXYZ query(q.x(), q.y(), q.z());
      const int found = pcl_.nearestKSearch(query, k, idx, d2);
      out.reserve(static_cast<size_t>(std::max(found, 0)));
      for (int i = 0; i < found; ++i) out.push_back({static_cast<int>(idx[i]), d2[i]});
    }
    return out;
  }

  Neighbor Nearest(const Eigen::Vector3d& p) const {
    const Eigen::Vector3f q = p.cast<float>();
    if (backend_ == NnBackend::kNanoflann) {
      uint32_t idx = 0;
      float d2 = 0.0f;
      nanoflann::KNNResultSet<float, uint32_t> result(1);
      result.init(&idx, &d2);
      nano_->findNeighbors(result, q.data(), nanoflann::SearchParams());
      return {static_cast<int>(idx), static_cast<double>(d2)};
    }
    const std::vector<Neighbor> one = KNearest(p, 1);
    return one.empty() ? Neighbor{} : one.front();
  }

  std::vector<Neighbor> WithinRadius(const Eigen::Vector3d& p, double radius, bool sorted) const {
    std::vector<Neighbor> out;
    const Eigen::Vector3f q = p.cast<float>();
    if (backend_ == NnBackend::kNanoflann) {
      std::vector<std::pair<uint32_t, float>> matches;
      nanoflann::SearchParams params;
      params.sorted = sorted;
      nano_->radiusSearch(q.data(), static_cast<float>(radius * radius), matches, params);
      out.reserve(matches.size());
      for (const auto& [i, d2] : matches) out.push_back({static_cast<int>(i), d2});
    } else {
      pcl::Indices idx;
      std::vector<float> d2;
      pcl_.radiusSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), radius, idx, d2);
      out.reserve(idx.size());
      for (size_t i = 0; i < idx.size(); ++i) out.push_back({static_cast<int>(idx[i]), d2[i]});
    }
    return out;
  }

 private:
  NnBackend backend_;
  FloatCloudAdaptor data_;
  std::unique_ptr<NanoTree> nano_;
  pcl::KdTreeFLANN<pcl::PointXYZ> pcl_;
};

NearestNeighborIndex::NearestNeighborIndex(const Eigen::Matrix3Xd& points, NnBackend backend)
    : size_(static_cast<int>(points.cols())), backend_(backend) {
  if (size_ > 0) impl_ = std::make_unique<Impl>(points, backend);
}

NearestNeighborIndex::~NearestNeighborIndex() = default;
NearestNeighborIndex::NearestNeighborIndex(NearestNeighborIndex&&) noexcept = default;
NearestNeighborIndex& NearestNeighborIndex::operator=(NearestNeighborIndex&&) noexcept = default;

Neighbor NearestNeighborIndex::Nearest(const Eigen::Vector3d& p) const {
  return impl_ ? impl_->Nearest(p) : Neighbor{};
}

std::vector<Neighbor> NearestNeighborIndex::KNearest(const Eigen::Vector3d& p, int k) const {
  return impl_ ? impl_->KNearest(p, k) : std::vector<Neighbor>{};
}

std::vector<Neighbor> NearestNeighborIndex::WithinRadius(const Eigen::Vector3d& p, double radius,
                                                         bool sorted) const {
  return impl_ ? impl_->WithinRadius(p, radius, sorted) : std::vector<Neighbor>{};
}

}  // namespace fitgrasp
