#pragma once

#include <limits>
#include <optional>

#include "absl/status/statusor.h"

#include "core/common/thread_pool.h"
#include "core/fitting/scene_pyramid.h"
#include "core/geometry/cloud_validation.h"
#include "core/geometry/normal_estimation.h"
#include "core/geometry/plane_segmentation.h"
#include "core/geometry/point_cloud.h"
#include "core/planning/bin_collision.h"
#include "core/planning/bin_model.h"
#include "core/planning/flat_parts.h"
#include "core/planning/grasp_collision_checker.h"
#include "core/planning/side_completion.h"

namespace fitgrasp {

/// How a request's cloud becomes the planning scene.
struct ScenePreparationOptions {
  /// Thin the cloud on a voxel of this size before anything else, metres (0 = keep all points).
  double voxel = 0.0015;
  CloudLimits limits = {};
  NormalEstimationOptions normals = {};  ///< Used when the request has no normals.
  ScenePyramidOptions pyramid = {};
  double bin_sample_spacing = 0.003;  ///< Spacing of the bin-model obstacle samples, metres.
  /// With a bin model, every accepted grasp is also tested against its walls and floor as
  /// solids (the samples above miss a part a millimetre into a wall).
  BinCollisionOptions bin_collision = {};
  double obstacle_cell = 0.008;  ///< Collision grid cell, metres.
  /// Leave the dominant plane (bin floor, table) out of the seeding region: a floor is never
  /// grasped, and k-means centres there waste ISF runs. It stays an obstacle (and, with
  /// isf_floor_band = 0, an ISF surface).
  bool exclude_support_plane = true;
  PlaneSegmentationOptions support_plane = {};
  /// The plane is fitted on the region thinned to this voxel (then inliers are taken from the
  /// full region), metres: RANSAC cost falls with the square of it.
  double support_plane_voxel = 0.005;
  /// With a bin model, seeds and grasp points must lie inside the bin: at least this far from the
  /// inner walls and above the floor, and at most `bin_height_margin` above the rim. Metres.
  double bin_wall_margin = 0.003;
  double bin_height_margin = 0.10;
  /// Virtual walls below the sharp edges of parts (see CompleteOccludedSides), added to the
  /// fitting surface and the obstacles. Needs the support plane.
  SideCompletionOptions side_completion = {};
  /// With a bin model, ISF fits against the bin's contents only, not the whole cloud:
  /// the walls, the rim and whatever is outside stay obstacles but are never a surface to
  /// grasp, and the k-d tree pyramid is built over a fraction of the points. The floor: see
  /// isf_floor_band.
  bool fit_bin_contents_only = true;
  /// Past the paper: ISF fits the parts, not the floor under them. Points within this distance of
  /// the support plane (bin floor or table), or just below it, are left out of the fitting
  /// surface; they stay obstacles. Floor points beside a part pull the fits onto a few spots: on
  /// the keyed shaft alone in the bin 98 of 128 ISF runs ended as duplicates with the floor in
  /// the surface, 17 of 37 without it. A band thinner than the floor noise leaves a sprinkle of
  /// floor points, worse than the whole floor (161 of 200 runs duplicates at 1 mm on a σ ≈ 0.9 mm
  /// cloud), so it widens to isf_floor_band_sigmas × the floor's measured noise (robust σ of the
  /// points within 5 mm of the plane), at most 5 mm. A band too wide cuts into the top faces of
  /// thin parts (a 3 mm washer) and leaves a sprinkle of them: 2.75 mm passed 3 of 14 grasps on
  /// light clutter, 2 mm 11 of 19. Ground truth on simulated bins, floor kept → 2 mm band: single
  /// parts 78/87 → 80/90 grasps pass, light clutter 11/17 → 11/19, heavy 15/23 → 15/23. Metres,
  /// [0, 0.005]; 0 keeps the floor.
  double isf_floor_band = 0.002;
  double isf_floor_band_sigmas = 2.0;  ///< >= 0.
  /// Past the paper, off by default: with a bin model, parts lying flat lower than
  /// bin_wall_margin (washers) are found by their neighbourhoods' median height (FindFlatParts).
  /// Their points join the region, flattened onto the part's height, and the ISF surface. The
  /// floor points it tells apart leave the ISF surface and the obstacle points (the bin model's
  /// floor samples and solids stand in for them, so fingertips may come closer to the floor than
  /// its noise), and virtual walls reach the floor in the ISF surface. For grippers that pick
  /// washers (grippers/washer).
  FlatPartOptions flat_parts = {};
};

/// Where the preparation of a scene spent its time, milliseconds.
struct ScenePreparationTimes {
  double thin_ms = 0.0;
  double normals_ms = 0.0;
  /// ROI / bin crop, support-plane removal, side completion and the ISF surface's selection.
  double region_ms = 0.0;
  /// The ISF pyramid (k-d trees) and the collision grid; built side by side with a pool, so
  /// they may overlap in time.
  double index_ms = 0.0;
  double obstacles_ms = 0.0;
  double total_ms = 0.0;
};

/// The first step of PlanningScene::Build, on its own: `cloud_C` thinned on `options.voxel`,
/// with normals estimated (options.normals, toward the sensor origin, on the pool's threads)
/// when it has none. The cloud is not validated here (ValidateSceneCloud). `times` (may be null)
/// gets thin_ms and normals_ms.
absl::StatusOr<PointCloud> ThinWithNormals(const PointCloud& cloud_C,
                                           const ScenePreparationOptions& options,
                                           ThreadPool* pool = nullptr,
                                           ScenePreparationTimes* times = nullptr);

/// kInvalidArgument naming the bad field.
absl::Status Validate(const ScenePreparationOptions& options);

/// A request's scene, prepared once and shared read-only by every ISF run and check: the thinned
/// cloud with normals (the surface ISF fits to), the region of interest (where seeds and grasp
/// centres may be), the ISF pyramid and the obstacle points (cloud + bin model). Thread-safe.
class PlanningScene {
 public:
  /// Validates the cloud (finite, sane extents: millimetre clouds are refused with a hint),
  /// thins it, estimates normals if missing (oriented toward the sensor origin, default the frame
  /// origin), crops the region, indexes everything. Errors: kInvalidArgument naming the problem
  /// (empty cloud, NaN, bad ROI, ROI with no point, bad bin); kNotFound when, with a bin model,
  /// the region holds nothing above the bin floor while the floor is in view (an empty bin; the
  /// planner answers it with zero grasps, stop reason "empty_bin"). With `pool` (not owned; the
  /// caller must not be one of its workers) the ISF pyramid and the collision grid are built at
  /// the same time.
  static absl::StatusOr<PlanningScene> Build(const PointCloud& cloud_C,
                                             const std::optional<AlignedBox>& roi_C,
                                             const std::optional<BinModel>& bin,
                                             const ScenePreparationOptions& options = {},
                                             ThreadPool* pool = nullptr);

  const PointCloud& cloud() const { return cloud_; }
  const PointCloud& region() const { return region_; }
  /// The region without the support plane (when found and excluded): where seeds are drawn.
  const PointCloud& seed_region() const { return seed_region_; }
  /// The support plane: the bin floor with a bin model, else the dominant plane (left out of
  /// seeding) when one was found. Oriented toward the sensor: normal·p + offset is the height of
  /// p above it.
  const std::optional<PlaneFit>& support_plane() const { return support_plane_; }
  const std::optional<AlignedBox>& roi() const { return roi_; }
  /// True when `p_C` may hold a seed or a grasp point: inside the ROI (if any) and inside the bin
  /// (if a bin model was given).
  bool InRegion(const Eigen::Vector3d& p_C) const;
  const ScenePyramid& pyramid() const { return pyramid_; }
  const SceneCollisionChecker& obstacles() const { return obstacles_; }
  /// The bin model's walls and floor as solids; null without a bin model.
  const BinCollisionChecker* bin_solids() const { return bin_solids_ ? &*bin_solids_ : nullptr; }
  int input_points() const { return input_points_; }
  /// Robust σ of the support plane's points about it, metres (0 without a plane, or with
  /// fewer than 100 points on it): the sensor's depth noise on the floor.
  double floor_noise() const { return floor_noise_; }
  /// Flat parts FindFlatParts found (0 unless flat_parts.min_height > 0).
  int flat_parts() const { return flat_parts_; }
  /// Virtual points added below sharp edges (part of cloud(), at its end).
  int virtual_points() const { return virtual_points_; }
  /// Whether point `i` of the ISF surface (pyramid level 0, as in Correspondences::scene_index)
  /// is a virtual point, not a measured one.
  bool IsVirtualSurfacePoint(int i) const {
    return i >= first_virtual_surface_point_ && i < pyramid_.level(0).points.cols();
  }
  double prepare_ms() const { return times_.total_ms; }
  const ScenePreparationTimes& times() const { return times_; }
  bool estimated_normals() const { return estimated_normals_; }

 private:
  PlanningScene(PointCloud cloud, PointCloud region, ScenePyramid pyramid,
                SceneCollisionChecker obstacles)
      : cloud_(std::move(cloud)),
        region_(std::move(region)),
        pyramid_(std::move(pyramid)),
        obstacles_(std::move(obstacles)) {}
  PointCloud cloud_;
  PointCloud region_;
  PointCloud seed_region_;
  std::optional<PlaneFit> support_plane_;
  std::optional<AlignedBox> roi_;
  ScenePyramid pyramid_;
  SceneCollisionChecker obstacles_;
  std::optional<BinCollisionChecker> bin_solids_;
  int input_points_ = 0;
  int virtual_points_ = 0;
  int flat_parts_ = 0;
  /// The level-0 surface's virtual points are its last ones, from this index on.
  int first_virtual_surface_point_ = std::numeric_limits<int>::max();
  double floor_noise_ = 0.0;
  std::optional<BinModel> bin_;
  Eigen::Isometry3d X_BC_ = Eigen::Isometry3d::Identity();  ///< bin_->X_CB⁻¹.
  double bin_wall_margin_ = 0.0;
  double bin_height_margin_ = 0.0;
  ScenePreparationTimes times_;
  bool estimated_normals_ = false;
};

}  // namespace fitgrasp
