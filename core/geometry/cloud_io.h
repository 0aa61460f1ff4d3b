#pragma once

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// Options for LoadPointCloud.
struct CloudLoadOptions {
  /// Multiplies every coordinate (0.001 for a cloud stored in millimetres). Must be > 0.
  double unit_scale = 1.0;
  /// Drop NaN/inf points (organized sensor clouds mark missing depth with NaN). When false, a
  /// non-finite point is an error.
  bool drop_non_finite = true;
};

/// Loads a `.pcd` or `.ply` point cloud with PCL's readers. Reads x/y/z, and normal_x/y/z and
/// `label` when present; the PCD VIEWPOINT (or PLY camera) becomes `sensor_origin` unless it is
/// the zero default. Keeps the organized width/height when nothing was dropped.
/// Errors: kNotFound (no such file), kInvalidArgument (unknown extension, unreadable content, no
/// x/y/z fields, no finite point, bad unit_scale) naming the file.
absl::StatusOr<PointCloud> LoadPointCloud(const std::string& path,
                                          const CloudLoadOptions& options = {});

/// Writes `cloud` as a binary PCD file (x y z [normal_x normal_y normal_z] [label]), with the
/// sensor origin as VIEWPOINT. Errors: kInvalidArgument for an empty path, kInternal when PCL
/// cannot write.
absl::Status SavePointCloudPcd(const std::string& path, const PointCloud& cloud);

}  // namespace fitgrasp
