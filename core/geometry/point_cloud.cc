#include "core/geometry/point_cloud.h"

#include <limits>

namespace fitgrasp {

AlignedBox BoundingBox(const Eigen::Matrix3Xd& points) {
  AlignedBox box;
  box.min.setConstant(std::numeric_limits<double>::infinity());
  box.max.setConstant(-std::numeric_limits<double>::infinity());
  if (points.cols() > 0) {
    box.min = points.rowwise().minCoeff();
    box.max = points.rowwise().maxCoeff();
  }
  return box;
}

PointCloud SelectPoints(const PointCloud& cloud, const std::vector<int>& indices) {
  PointCloud out;
  out.frame_id = cloud.frame_id;
  out.sensor_origin = cloud.sensor_origin;
  const int n = static_cast<int>(indices.size());
  out.points.resize(3, n);
  const bool normals = cloud.has_normals();
  const bool labels = cloud.has_labels();
  if (normals) out.normals.resize(3, n);
  if (labels) out.labels.resize(n);
  for (int i = 0; i < n; ++i) {
    const int k = indices[i];
    out.points.col(i) = cloud.points.col(k);
    if (normals) out.normals.col(i) = cloud.normals.col(k);
    if (labels) out.labels[i] = cloud.labels[k];
  }
  out.width = n;
  out.height = 1;
  return out;
}

PointCloud RemoveNonFinite(const PointCloud& cloud, int* dropped) {
  std::vector<int> keep;
  keep.reserve(cloud.size());
  bool normals_ok = cloud.has_normals();
  for (int i = 0; i < cloud.size(); ++i) {
    if (!cloud.points.col(i).allFinite()) continue;
    if (normals_ok && !cloud.normals.col(i).allFinite()) normals_ok = false;
    keep.push_back(i);
  }
  if (dropped != nullptr) *dropped = cloud.size() - static_cast<int>(keep.size());
  PointCloud out = SelectPoints(cloud, keep);
  if (!normals_ok) out.normals.resize(3, 0);
  return out;
}

PointCloud CropToBox(const PointCloud& cloud, const AlignedBox& box) {
  std::vector<int> keep;
  keep.reserve(cloud.size());
  for (int i = 0; i < cloud.size(); ++i) {
    if (box.Contains(cloud.points.col(i))) keep.push_back(i);
  }
  return SelectPoints(cloud, keep);
}

}  // namespace fitgrasp
