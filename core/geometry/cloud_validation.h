#pragma once

#include "absl/status/status.h"

#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// Limits a scene cloud must satisfy before planning.
struct CloudLimits {
  int min_points = 10;               ///< Fewer points cannot describe a graspable surface.
  int max_points = 5'000'000;        ///< Above a 1.3 MP sensor x 3, with headroom.
  double max_extent = 10.0;          ///< Metres; a bin scene larger than this is likely mm or junk.
  double max_abs_coordinate = 50.0;  ///< Metres from the frame origin.
};

/// Checks that `cloud` is a plausible scene in metres: point count within limits, every
/// coordinate finite, extents and distances within limits (with a hint when the numbers look
/// like millimetres), normals either absent or one finite unit vector per point, labels either
/// absent or one per point. kInvalidArgument names the first offending value.
absl::Status ValidateSceneCloud(const PointCloud& cloud, const CloudLimits& limits = {});

}  // namespace fitgrasp
