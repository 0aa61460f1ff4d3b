#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/plane_segmentation.h"
#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// Options of FindFlatParts. Off by default (min_height = 0).
struct FlatPartOptions {
  /// A flat part's top face stands at least this high above the support plane, as the median
  /// height of each point's neighbourhood, metres (0 = off). The simulated floor's depth noise is
  /// σ ≈ 0.9 mm: a point's own height cannot tell a 2 mm washer from the floor, the median of its
  /// neighbours (about 8 at 1.5 mm spacing within 2.5 mm, σ ≈ 0.4 mm) can.
  double min_height = 0.0;
  /// Points up to this high are looked at; what stands higher within `radius` of a candidate
  /// part is another part's body, and the candidate (that part's base) is not a flat part ...
  double max_height = 0.006;
  /// ... unless at most this fraction of its points have such a point beside them (the top
  /// face's own noise: a 3 mm washer's reaches 6 mm at 3.3 σ).
  double max_beside_higher = 0.1;
  double radius = 0.0025;  ///< Neighbourhood radius in the support plane, metres.
  /// A found part's edge is then drawn where the mean height over this radius crosses half the
  /// part's, metres: the first radius put it up to 1.25 mm into the fender washer's bore ...
  double edge_radius = 0.002;
  /// ... keeping the points with at least this fraction of their neighbours (within `radius`)
  /// drawn too.
  double edge_support = 0.4;
  int min_points = 30;  ///< Fewer points are noise, not a part (a simulated washer has ~420).
};

/// What FindFlatParts made of the cloud's points.
enum class FlatPartRole : uint8_t {
  kOther = 0,     ///< Not looked at (outside `inside`, or higher than max_height), or a base.
  kFlatPart = 1,  ///< On a flat part's top face: moved onto its median height, normal up.
  kFloor = 2,     ///< Floor: its neighbourhood's median is lower than min_height, or it is in
                  ///< a patch above it of fewer than min_points (the floor's noise).
};

struct FlatParts {
  std::vector<FlatPartRole> role;  ///< One per cloud point.
  int parts = 0;
  int part_points = 0;
  int floor_points = 0;
};

/// Past the paper: finds parts lying flat that are lower than the bin's floor margin (a 2 mm
/// washer), which the planner would otherwise take for floor. Looks at the points of `cloud` with
/// `inside(i)` that stand between 5 mm below `plane` and max_height above it (`plane` oriented
/// up: normal·p + offset is the height). Each point's neighbourhood (within `radius`, measured
/// along the plane) gives a median height; points whose median reaches min_height are linked
/// into parts over that radius. A part with at least min_points points, at most
/// max_beside_higher of them with a point higher than max_height beside them, is a flat part.
/// Its edge is drawn again (edge_radius, edge_support), and its points are moved onto the
/// part's median height (along the plane's normal) with their normals set to it, so that side
/// completion finds the part's edges and ISF a flat face. The other points looked at are floor,
/// except a taller part's foot. Modifies `cloud` in place.
FlatParts FindFlatParts(PointCloud* cloud, const PlaneFit& plane,
                        const std::function<bool(int)>& inside, const FlatPartOptions& options);

}  // namespace fitgrasp
