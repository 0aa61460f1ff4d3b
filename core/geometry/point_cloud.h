#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace fitgrasp {

/// A point cloud in one frame (named by `frame_id`, usually the camera C), metres.
/// `points` holds one point per column. `normals` is empty or the same size, unit length,
/// pointing out of the surface (toward the sensor for a scene cloud). `labels` is empty or one
/// id per point (the simulator writes object ids; -1 = background/bin). An organized cloud keeps
/// `width * height == size()`; otherwise `height == 1`.
struct PointCloud {
  Eigen::Matrix3Xd points;
  Eigen::Matrix3Xd normals;
  std::vector<int32_t> labels;
  std::optional<Eigen::Vector3d> sensor_origin;  ///< In the cloud's frame, metres.
  std::string frame_id = "camera";
  int width = 0;   ///< Organized width, 0 when unorganized.
  int height = 0;  ///< Organized height, 0 when unorganized.

  int size() const { return static_cast<int>(points.cols()); }
  bool empty() const { return points.cols() == 0; }
  bool has_normals() const { return normals.cols() == points.cols() && points.cols() > 0; }
  bool has_labels() const { return static_cast<int>(labels.size()) == size() && size() > 0; }
};

/// Axis-aligned box, metres. Empty when any `max < min`.
struct AlignedBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();

  bool Contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  bool IsEmpty() const { return (max.array() < min.array()).any(); }
  Eigen::Vector3d Extent() const { return max - min; }
  Eigen::Vector3d Center() const { return 0.5 * (min + max); }
};

/// Bounding box of `points` (3xN). Empty input gives an empty box (min = +inf, max = -inf).
AlignedBox BoundingBox(const Eigen::Matrix3Xd& points);

/// The points (and normals, labels) whose index is in `indices`, in that order.
PointCloud SelectPoints(const PointCloud& cloud, const std::vector<int>& indices);

/// Drops points with a NaN or infinite coordinate (and their normals/labels). If any kept point
/// has a non-finite normal, all normals are dropped (the caller re-estimates them). The result is
/// unorganized. Stores the number of points dropped in `*dropped` when it is non-null.
PointCloud RemoveNonFinite(const PointCloud& cloud, int* dropped = nullptr);

/// The points inside `box` (inclusive).
PointCloud CropToBox(const PointCloud& cloud, const AlignedBox& box);

}  // namespace fitgrasp
