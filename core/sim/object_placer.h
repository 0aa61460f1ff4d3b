#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/sim/object_model.h"
#include "core/sim/scene_description.h"

namespace fitgrasp {

/// Options for DropAndSettle.
struct PlacementOptions {
  uint64_t seed = 1;  ///< Seed of every random choice (orientations, drop positions, settling).
  /// Gap left between resting bodies, metres (> 0, <= 1 mm): parts end this close to their
  /// supports, never closer, so no two bodies interpenetrate.
  double contact_gap = 1e-4;
  /// Most quasi-static settling proposals per part after it lands (>= 0): small tilts, turns and
  /// shifts kept when they lower the part's centre of mass without collision; settling stops
  /// early once even halved steps find nothing lower.
  int settle_iterations = 24;
  double settle_angle = 0.15;   ///< Standard deviation of a settling tilt, rad (> 0).
  double settle_shift = 0.003;  ///< Standard deviation of a settling shift, metres (>= 0).
  /// Drop positions tried per part before giving up (>= 1). A try fails when the part would come to
  /// rest with its centre of mass above the bin's rim.
  int max_attempts = 12;
  /// Clearance kept from the inner walls, metres (>= 0).
  double wall_margin = 5e-4;
};

/// Checks every field of `options`. Errors: kInvalidArgument naming the field and value.
absl::Status Validate(const PlacementOptions& options);

/// Where each dropped part came to rest.
struct PlacementResult {
  std::vector<Eigen::Isometry3d> X_WO;  ///< One pose per entry of `drop_order`, world frame.
  int distance_queries = 0;             ///< FCL distance queries spent (for profiling).
};

/// Drops the parts `models[drop_order[i]]` (meshes in their frames O, metres) one after the other
/// into `bin` and lets each settle: every part starts in a resting orientation on a flat floor
/// (quasi-static tipping from a random orientation), turned by a random yaw, above the pile at a
/// random spot inside the walls; it falls straight down by conservative advancement on FCL
/// distances (so it cannot tunnel through anything) to `contact_gap` above the floor or the parts
/// below; unless it landed flat on the floor, it then tilts and slides while that lowers its
/// centre of mass. Parts stay inside the inner
/// walls and never interpenetrate. Deterministic for a given seed.
/// Errors (kInvalidArgument): bad options or bin, an empty mesh, a part whose footprint does not
/// fit the inner floor in any orientation tried ("bin smaller than the part"), or a bin too small
/// to take all parts below its rim (naming the part and the count placed).
absl::StatusOr<PlacementResult> DropAndSettle(const BinDescription& bin,
                                              const std::vector<SimObjectModel>& models,
                                              const std::vector<int>& drop_order,
                                              const PlacementOptions& options = {});

}  // namespace fitgrasp
