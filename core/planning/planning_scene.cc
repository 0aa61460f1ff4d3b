#include "core/planning/planning_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "absl/strings/str_format.h"

#include "core/common/status_macros.h"
#include "core/geometry/voxel_filter.h"

namespace fitgrasp {
namespace {

using Clock = std::chrono::steady_clock;

// At least wall_margin inside the inner walls, floor_margin above the floor (negative: below it)
// and at most height_margin above the rim.
// X_BC = bin.X_CB⁻¹, computed once by the caller (inverting it per point cost 14 % of scene
// preparation).
bool InsideBin(const BinModel& bin, const Eigen::Isometry3d& X_BC, double wall_margin,
               double floor_margin, double height_margin, const Eigen::Vector3d& p_C) {
  const Eigen::Vector3d p_B = X_BC * p_C;
  return std::abs(p_B.x()) <= 0.5 * bin.inner_size.x() - wall_margin &&
         std::abs(p_B.y()) <= 0.5 * bin.inner_size.y() - wall_margin && p_B.z() >= floor_margin &&
         p_B.z() <= bin.wall_height + height_margin;
}

// Below the floor by this much still counts as the floor (noise), metres.
constexpr double kFloorDepthTolerance = 0.005;

// Floor points that make a region without anything above the floor an empty bin, not a region
// of interest that misses the cloud.
constexpr int kMinFloorPoints = 100;

// The bin's inner floor as a plane in C, its normal +z_B (up out of the bin).
PlaneFit BinFloor(const BinModel& bin) {
  PlaneFit floor;
  floor.normal = bin.X_CB.linear().col(2);
  floor.offset = -floor.normal.dot(bin.X_CB.translation());
  return floor;
}

// Floor noise σ̂ = 1.4826 · MAD of the signed distances of the points within
// kFloorDepthTolerance of the plane (parts touching the floor are few of them); 0 when fewer
// than 100 are. `plane` is oriented toward the sensor; `behind` counts the points farther below.
double FloorNoise(const PointCloud& cloud, const PlaneFit& plane, int* behind) {
  std::vector<double> h;
  *behind = 0;
  for (int i = 0; i < cloud.size(); ++i) {
    const double d = plane.normal.dot(cloud.points.col(i)) + plane.offset;
    if (std::abs(d) < kFloorDepthTolerance) h.push_back(d);
    if (d <= -kFloorDepthTolerance) ++*behind;
  }
  if (h.size() < 100) return 0.0;
  const auto mid = h.begin() + static_cast<long>(h.size() / 2);
  std::nth_element(h.begin(), mid, h.end());
  const double median = *mid;
  for (double& d : h) d = std::abs(d - median);
  std::nth_element(h.begin(), mid, h.end());
  return 1.4826 * *mid;
}

// The floor band left out of the ISF surface: max(isf_floor_band, isf_floor_band_sigmas · σ̂),
// at most kFloorDepthTolerance. Without a bin model the plane is only a support (a table) when
// next to nothing lies behind it: the dominant plane of a scene may also be a large face of a
// part.
double FloorBand(double noise, int behind, int cloud_size, bool is_bin_floor,
                 const ScenePreparationOptions& o) {
  if (!(o.isf_floor_band > 0.0)) return 0.0;
  if (!is_bin_floor && behind > cloud_size / 100) return 0.0;
  return std::min(std::max(o.isf_floor_band, o.isf_floor_band_sigmas * noise),
                  kFloorDepthTolerance);
}

}  // namespace

absl::Status Validate(const ScenePreparationOptions& o) {
  if (!(o.voxel >= 0.0) || o.voxel > 0.05) {
    return absl::InvalidArgumentError(
        absl::StrFormat("scene.voxel must be in [0, 0.05] m, got %g", o.voxel));
  }
  if (!(o.isf_floor_band >= 0.0) || o.isf_floor_band > kFloorDepthTolerance) {
    return absl::InvalidArgumentError(
        absl::StrFormat("scene.isf_floor_band must be in [0, %g] m, got %g", kFloorDepthTolerance,
                        o.isf_floor_band));
  }
  if (!(o.isf_floor_band_sigmas >= 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "scene.isf_floor_band_sigmas must be >= 0, got %g", o.isf_floor_band_sigmas));
  }
  const FlatPartOptions& f = o.flat_parts;
  if (!(f.min_height >= 0.0) || !(f.max_height > f.min_height) || f.max_height > 0.02) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "scene.flat_parts needs 0 <= min_height < max_height <= 0.02 m, got %g and %g",
        f.min_height, f.max_height));
  }
  if (!(f.radius > 0.0) || f.radius > 0.01 || !(f.edge_radius > 0.0) || f.edge_radius > 0.01 ||
      f.min_points < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "scene.flat_parts.radius and edge_radius must be in (0, 0.01] m and min_points >= 1, "
        "got %g, %g and %d",
        f.radius, f.edge_radius, f.min_points));
  }
  if (!(f.max_beside_higher >= 0.0 && f.max_beside_higher <= 1.0) ||
      !(f.edge_support >= 0.0 && f.edge_support <= 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "scene.flat_parts.max_beside_higher and edge_support must be in [0, 1], got %g and %g",
        f.max_beside_higher, f.edge_support));
  }
  const SideCompletionOptions& w = o.side_completion;
  if (!(w.cell > 0.0) || !(w.min_step > 0.0) || !(w.spacing > 0.0) || !(w.max_depth >= 0.0) ||
      w.look_ahead_cells < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "scene.side_completion needs cell, min_step and spacing > 0 m, max_depth >= 0 m and "
        "look_ahead_cells >= 1, got %g, %g, %g, %g and %d",
        w.cell, w.min_step, w.spacing, w.max_depth, w.look_ahead_cells));
  }
  if (!(w.min_wall_lean >= 0.0) || !(w.max_wall_lean >= 0.0) ||
      !(w.max_wall_lean < 0.5 * std::numbers::pi) || !(w.lean_band_near >= 0.0) ||
      !(w.lean_band_far > w.lean_band_near) || w.lean_min_points < 1 ||
      !(w.min_lean_agreement >= 0.0 && w.min_lean_agreement <= 1.0) ||
      !(w.max_lean_change >= 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "scene.side_completion's wall lean needs min_wall_lean >= 0, 0 <= max_wall_lean < pi/2 "
        "rad, 0 <= lean_band_near < lean_band_far m, lean_min_points >= 1, min_lean_agreement in "
        "[0, 1] and max_lean_change >= 0, got %g, %g, %g, %g, %d, %g and %g",
        w.min_wall_lean, w.max_wall_lean, w.lean_band_near, w.lean_band_far, w.lean_min_points,
        w.min_lean_agreement, w.max_lean_change));
  }
  if (!(o.bin_sample_spacing > 0.0) || !(o.obstacle_cell > 0.0)) {
    return absl::InvalidArgumentError(
        "scene.bin_sample_spacing and scene.obstacle_cell must be > 0");
  }
  if (absl::Status s = Validate(o.bin_collision); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrFormat("scene.%s", s.message()));
  }
  return absl::OkStatus();
}

absl::StatusOr<PointCloud> ThinWithNormals(const PointCloud& cloud_C,
                                           const ScenePreparationOptions& options, ThreadPool* pool,
                                           ScenePreparationTimes* times) {
  auto t = Clock::now();
  auto lap = [&t] {
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - t).count();
    t = now;
    return ms;
  };
  PointCloud cloud = options.voxel > 0.0 ? VoxelThin(cloud_C, options.voxel) : cloud_C;
  cloud.sensor_origin = cloud_C.sensor_origin;
  const double thin_ms = lap();
  if (!cloud.has_normals()) {
    NormalEstimationOptions normals = options.normals;
    if (!normals.viewpoint)
      normals.viewpoint = cloud_C.sensor_origin.value_or(Eigen::Vector3d::Zero());
    // As many threads as the pool has: the estimate is most of the preparation of a cloud that
    // comes without normals (a 212k-point Kinect scene: 2.3 of 3.1 s on one thread).
    if (pool != nullptr) normals.threads = std::max(normals.threads, pool->num_threads());
    FITGRASP_ASSIGN_OR_RETURN(cloud.normals, EstimateNormals(cloud, normals));
  }
  if (times != nullptr) {
    times->thin_ms = thin_ms;
    times->normals_ms = lap();
  }
  return cloud;
}

absl::StatusOr<PlanningScene> PlanningScene::Build(const PointCloud& cloud_C,
                                                   const std::optional<AlignedBox>& roi_C,
                                                   const std::optional<BinModel>& bin,
                                                   const ScenePreparationOptions& options,
                                                   ThreadPool* pool) {
  const auto t0 = Clock::now();
  FITGRASP_RETURN_IF_ERROR(Validate(options));
  FITGRASP_RETURN_IF_ERROR(ValidateSceneCloud(cloud_C, options.limits));
  if (roi_C) {
    if (!roi_C->min.allFinite() || !roi_C->max.allFinite() || roi_C->IsEmpty()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "region of interest is empty or not finite: min (%g, %g, %g), max (%g, %g, %g)",
          roi_C->min.x(), roi_C->min.y(), roi_C->min.z(), roi_C->max.x(), roi_C->max.y(),
          roi_C->max.z()));
    }
  }
  if (bin) FITGRASP_RETURN_IF_ERROR(Validate(*bin));

  ScenePreparationTimes times;
  auto lap = [last = Clock::now()]() mutable {
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    return ms;
  };
  const bool estimated = !cloud_C.has_normals();
  FITGRASP_ASSIGN_OR_RETURN(PointCloud cloud, ThinWithNormals(cloud_C, options, pool, &times));
  lap();
  const Eigen::Isometry3d X_BC = bin ? bin->X_CB.inverse() : Eigen::Isometry3d::Identity();
  // Parts flatter than the floor margin, told apart from the floor (off by default).
  std::vector<FlatPartRole> roles;
  int flat_parts = 0;
  if (bin && options.flat_parts.min_height > 0.0) {
    FlatParts flat = FindFlatParts(
        &cloud, BinFloor(*bin),
        [&](int i) {
          const Eigen::Vector3d p = cloud.points.col(i);
          return (!roi_C || roi_C->Contains(p)) &&
                 InsideBin(*bin, X_BC, options.bin_wall_margin, -kFloorDepthTolerance,
                           options.bin_height_margin, p);
        },
        options.flat_parts);
    roles = std::move(flat.role);
    flat_parts = flat.parts;
  }
  auto role = [&roles](int i) {
    return i < static_cast<int>(roles.size()) ? roles[static_cast<size_t>(i)]
                                              : FlatPartRole::kOther;
  };
  std::vector<int> inside;
  inside.reserve(static_cast<size_t>(cloud.size()));
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    if (roi_C && !roi_C->Contains(p)) continue;
    if (role(i) == FlatPartRole::kFloor) continue;  // Floor noise past the margin too.
    if (bin && role(i) != FlatPartRole::kFlatPart &&
        !InsideBin(*bin, X_BC, options.bin_wall_margin, options.bin_wall_margin,
                   options.bin_height_margin, p)) {
      continue;
    }
    inside.push_back(i);
  }
  PointCloud region = SelectPoints(cloud, inside);
  if (region.size() < 10 && bin) {
    // Nothing above the floor, but the floor itself in view: the bin is empty (or holds only
    // parts flatter than the floor margin). An operating state, not a bad request.
    int floor_points = 0;
    for (int i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3d p = cloud.points.col(i);
      if ((!roi_C || roi_C->Contains(p)) &&
          InsideBin(*bin, X_BC, options.bin_wall_margin, -kFloorDepthTolerance,
                    options.bin_height_margin, p)) {
        ++floor_points;
      }
    }
    if (floor_points - region.size() >= kMinFloorPoints) {
      return absl::NotFoundError(absl::StrFormat(
          "nothing to grasp above the bin floor: %d points inside the bin%s lie on its floor "
          "(within %.0f mm), %d above it (of %d in the cloud)",
          floor_points - region.size(), roi_C ? " and the region of interest" : "",
          options.bin_wall_margin * 1e3, region.size(), cloud.size()));
    }
  }
  if (region.size() < 10) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the region of interest%s holds %d points of the %d-point cloud; at least 10 are needed",
        bin ? " (inside the bin)" : "", region.size(), cloud.size()));
  }
  std::optional<PlaneFit> plane;
  PointCloud seed_region = region;
  if (bin) {
    // The bin floor is the support plane; the region (above the floor by the wall margin)
    // already holds no floor point.
    plane = BinFloor(*bin);
  } else if (options.exclude_support_plane) {
    // Fit on a thinned copy (RANSAC is quadratic in density), take inliers from the full region.
    const Eigen::Matrix3Xd coarse = VoxelThin(region, options.support_plane_voxel).points;
    plane = FindDominantPlane(coarse, options.support_plane);
    if (plane) {
      std::vector<int> keep;
      for (int i = 0; i < region.size(); ++i) {
        if (std::abs(plane->normal.dot(region.points.col(i)) + plane->offset) >
            options.support_plane.distance) {
          keep.push_back(i);
        }
      }
      // A region that is all plane (an empty table) keeps its points: seeds there fail honestly.
      if (keep.size() >= 10) seed_region = SelectPoints(region, keep);
    }
  }
  // Toward the sensor: heights above the floor are then plain signed distances everywhere.
  const Eigen::Vector3d sensor = cloud.sensor_origin.value_or(Eigen::Vector3d::Zero());
  if (plane && plane->normal.dot(sensor) + plane->offset < 0.0) {
    plane->normal = -plane->normal;
    plane->offset = -plane->offset;
  }
  // Hidden vertical sides below sharp edges become part of the surface and the obstacles.
  int virtual_points = 0;
  const int measured_points = cloud.size();
  if (plane && options.side_completion.enabled) {
    region.sensor_origin = cloud.sensor_origin;
    const PointCloud walls = CompleteOccludedSides(region, *plane, options.side_completion,
                                                   /*floor_beyond_extent=*/bin.has_value());
    virtual_points = walls.size();
    if (virtual_points > 0) {
      const int n = cloud.size();
      cloud.points.conservativeResize(3, n + virtual_points);
      cloud.points.rightCols(virtual_points) = walls.points;
      cloud.normals.conservativeResize(3, n + virtual_points);
      cloud.normals.rightCols(virtual_points) = walls.normals;
      if (cloud.has_labels() || static_cast<int>(cloud.labels.size()) == n) {
        cloud.labels.insert(cloud.labels.end(), walls.labels.begin(), walls.labels.end());
      }
      cloud.width = cloud.size();
      cloud.height = 1;
    }
  }
  // What ISF fits: the whole cloud or the bin's contents, without the floor band.
  const bool contents_only = bin && options.fit_bin_contents_only;
  int behind = 0;
  const double floor_noise = plane ? FloorNoise(cloud, *plane, &behind) : 0.0;
  const double band =
      plane ? FloorBand(floor_noise, behind, cloud.size(), bin.has_value(), options) : 0.0;
  PointCloud surface;
  std::vector<int> keep;
  if (contents_only || band > 0.0) {
    keep.reserve(static_cast<size_t>(cloud.size()));
    for (int i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3d p = cloud.points.col(i);
      if (contents_only && !InsideBin(*bin, X_BC, options.bin_wall_margin, -kFloorDepthTolerance,
                                      options.bin_height_margin, p)) {
        continue;
      }
      if (!roles.empty()) {
        // Flat parts told apart from the floor: their points and the virtual walls (at the
        // cloud's end) are fitted down to the floor, the floor's points are not.
        if (i >= measured_points || role(i) == FlatPartRole::kFlatPart) {
          keep.push_back(i);
          continue;
        }
        if (role(i) == FlatPartRole::kFloor) continue;
      }
      if (band > 0.0) {  // Within the band above the floor or the noise just below it.
        const double h = plane->normal.dot(p) + plane->offset;
        if (h < band && h > -kFloorDepthTolerance) continue;
      }
      keep.push_back(i);
    }
    // A scene that is all floor keeps it: seeds there then fail honestly.
    if (keep.size() >= 4) surface = SelectPoints(cloud, keep);
  }
  times.region_ms = lap();
  // The ISF pyramid and the collision grid are independent: built side by side on the pool.
  const PointCloud& fitted = surface.size() > 0 ? surface : cloud;
  // The walls are at the cloud's end and `keep` is ascending: the fitted surface's virtual points
  // are its last ones.
  const int first_virtual =
      surface.size() > 0
          ? static_cast<int>(std::lower_bound(keep.begin(), keep.end(), measured_points) -
                             keep.begin())
          : measured_points;
  absl::StatusOr<ScenePyramid> pyramid = absl::InternalError("scene pyramid not built");
  std::optional<SceneCollisionChecker> checker;
  auto build = [&](int task) {
    const auto start = Clock::now();
    if (task == 0) {
      pyramid = ScenePyramid::Build(fitted, options.pyramid);
      times.index_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      return;
    }
    Eigen::Matrix3Xd obstacles = cloud.points;
    if (!roles.empty()) {  // Without the floor's points: the bin model's floor stands for them.
      int n = 0;
      for (int i = 0; i < cloud.size(); ++i) {
        if (role(i) != FlatPartRole::kFloor) obstacles.col(n++) = cloud.points.col(i);
      }
      obstacles.conservativeResize(3, n);
    }
    if (bin) {
      const Eigen::Matrix3Xd walls = SampleBinSurfaces(*bin, options.bin_sample_spacing);
      const long n = obstacles.cols();
      obstacles.conservativeResize(3, n + walls.cols());
      obstacles.rightCols(walls.cols()) = walls;
    }
    checker.emplace(obstacles, options.obstacle_cell);
    times.obstacles_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  if (pool != nullptr) {
    pool->ParallelFor(2, build);
  } else {
    build(0);
    build(1);
  }
  if (!pyramid.ok()) return pyramid.status();
  PlanningScene scene(std::move(cloud), std::move(region), *std::move(pyramid),
                      *std::move(checker));
  scene.roi_ = roi_C;
  scene.bin_ = bin;
  if (bin) {
    absl::StatusOr<BinCollisionChecker> solids =
        BinCollisionChecker::Create(*bin, options.bin_collision);
    if (!solids.ok()) return solids.status();
    scene.bin_solids_ = *std::move(solids);
  }
  scene.X_BC_ = X_BC;
  scene.bin_wall_margin_ = options.bin_wall_margin;
  scene.bin_height_margin_ = options.bin_height_margin;
  scene.seed_region_ = std::move(seed_region);
  scene.support_plane_ = std::move(plane);
  scene.input_points_ = cloud_C.size();
  scene.virtual_points_ = virtual_points;
  scene.flat_parts_ = flat_parts;
  scene.first_virtual_surface_point_ = first_virtual;
  scene.floor_noise_ = floor_noise;
  scene.estimated_normals_ = estimated;
  times.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  scene.times_ = times;
  return scene;
}

bool PlanningScene::InRegion(const Eigen::Vector3d& p_C) const {
  if (roi_ && !roi_->Contains(p_C)) return false;
  return !bin_ ||
         InsideBin(*bin_, X_BC_, bin_wall_margin_, bin_wall_margin_, bin_height_margin_, p_C);
}

}  // namespace fitgrasp
