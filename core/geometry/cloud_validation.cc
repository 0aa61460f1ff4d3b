#include "core/geometry/cloud_validation.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace fitgrasp {

absl::Status ValidateSceneCloud(const PointCloud& cloud, const CloudLimits& limits) {
  if (cloud.size() < limits.min_points) {
    return absl::InvalidArgumentError(absl::StrCat(
        "point cloud has ", cloud.size(), " points; at least ", limits.min_points, " are needed"));
  }
  if (cloud.size() > limits.max_points) {
    return absl::InvalidArgumentError(absl::StrCat("point cloud has ", cloud.size(),
                                                   " points; the limit is ", limits.max_points));
  }
  for (int i = 0; i < cloud.size(); ++i) {
    if (!cloud.points.col(i).allFinite()) {
      return absl::InvalidArgumentError(absl::StrFormat("point %d is not finite: (%g, %g, %g)", i,
                                                        cloud.points(0, i), cloud.points(1, i),
                                                        cloud.points(2, i)));
    }
  }
  const AlignedBox box = BoundingBox(cloud.points);
  const double extent = box.Extent().maxCoeff();
  const double far = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  if (extent > limits.max_extent || far > limits.max_abs_coordinate) {
    const bool looks_mm = extent > 20.0 && extent < 20000.0;
    return absl::InvalidArgumentError(absl::StrFormat(
        "point cloud extent %.4g m (largest |coordinate| %.4g m) exceeds the limits (%.4g m, "
        "%.4g m)%s",
        extent, far, limits.max_extent, limits.max_abs_coordinate,
        looks_mm ? ": the values look like millimetres; clouds must be in metres" : ""));
  }
  if (cloud.normals.cols() != 0) {
    if (cloud.normals.cols() != cloud.points.cols()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "point cloud has ", cloud.size(), " points but ", cloud.normals.cols(), " normals"));
    }
    for (int i = 0; i < cloud.size(); ++i) {
      const double norm = cloud.normals.col(i).norm();
      if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3) {
        return absl::InvalidArgumentError(
            absl::StrFormat("normal %d is not a finite unit vector (length %g)", i, norm));
      }
    }
  }
  if (!cloud.labels.empty() && static_cast<int>(cloud.labels.size()) != cloud.size()) {
    return absl::InvalidArgumentError(absl::StrCat("point cloud has ", cloud.size(), " points but ",
                                                   cloud.labels.size(), " labels"));
  }
  return absl::OkStatus();
}

}  // namespace fitgrasp
