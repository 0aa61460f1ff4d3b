#pragma once

#include <optional>

#include <Eigen/Core>

#include "core/fitting/free_rotation.h"
#include "core/fitting/scene_pyramid.h"

namespace fitgrasp {

/// Options of ShaftAxis. Lengths in metres.
struct ShaftAxisOptions {
  double reach = 0.030;  ///< Scene points within this of the free axis's point are looked at.
  /// ... and only those within this of the shaft's radius (their median distance to the axis):
  /// a bolt's head, a shaft's step or a neighbour lie off the band.
  double radial_band = 0.002;
  /// ... whose normals are within asin(this) of square to the axis (0.5: 30°): a step's face or
  /// a head's underside is not the shaft's side.
  double max_normal_along = 0.5;
  int min_points = 40;  ///< Fewer: no axis.
  /// The points' spread along their principal direction must be at least this many times the
  /// next one (a patch, not a strip, says nothing about the axis).
  double min_elongation = 3.0;
  /// Turns beyond this from the fit's own axis are not believed (another part, a bent view), rad
  /// (10°).
  double max_angle = 0.17453292519943295;
};

/// Past the paper: the axis of the round part a groove holds, from the scene itself. A groove
/// short against the shaft (the default gripper's fingers are 14 mm wide) leaves its pitch
/// about the jaw axis loosely held by noisy points: on the 20 mm shaft, fits pitched 4.2-4.6°
/// along the shaft put a lip into its hidden underside (6 of 7 such grasps failed the
/// ground-truth check, plan seeds 1-3). The visible upper side of the shaft, over a longer
/// stretch than the groove, fixes the direction better: the principal direction of the level-0
/// points within `reach` of `free.point` that lie in a band around the median distance to the
/// free axis, with normals across it. Returns that direction (unit, signed like `free.axis`) when
/// the points are elongated enough and it lies within max_angle of `free.axis`, else nullopt.
std::optional<Eigen::Vector3d> ShaftAxis(const ScenePyramid& scene, const FreeRotation& free,
                                         const ShaftAxisOptions& options = {});

}  // namespace fitgrasp
