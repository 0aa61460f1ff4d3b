#pragma once

#include <optional>

#include <Eigen/Core>

#include "core/fitting/free_rotation.h"
#include "core/fitting/scene_pyramid.h"

namespace fitgrasp {

/// Options of ShaftAxis. Lengths in metres.
struct ShaftAxisOptions {
  double reach = 0.030;  ///< Scene points within this of the free axis's point are looked at.
  /// ... whose normals are within asin(this) of square to the fit's free axis (0.5: 30°): a
  /// step's face or a head's underside is not the shaft's side.
  double max_normal_along = 0.5;
  int min_points = 40;  ///< Fewer: no axis.
  /// The normals' scatter across the axis must be at least this many times the scatter along
  /// it: normals that fan out in every direction (a ball, a corner) say nothing about an axis.
  double min_elongation = 3.0;
  /// Turns beyond this from the fit's own axis are not believed (another part, a bent view), rad
  /// (10°).
  double max_angle = 0.17453292519943295;
};

/// Past the paper: the axis of the round part a groove holds, from the scene itself. A groove
/// short against the shaft (the default gripper's fingers are 14 mm wide) leaves its pitch
/// about the jaw axis loosely held by noisy points: on the 20 mm shaft, fits pitched 4.2-4.6°
/// along the shaft put a lip into its hidden underside (6 of 7 such grasps failed the
/// ground-truth check, plan seeds 1-3). The visible side of the shaft over a longer stretch than
/// the groove fixes the direction better: a round part's normals are square to its axis, so the
/// axis is the direction least along the level-0 normals within `reach` of `free.point` (the
/// smallest eigenvector of their scatter), whatever the radius: a stepped shaft's sections agree.
/// Returns it (unit, signed like `free.axis`) when the normals fan out enough across it and it
/// lies within max_angle of `free.axis`, else nullopt. A first version took the principal
/// direction of the points instead: on the stepped shaft 16/24/16 its fits came out pitched up
/// to 15°.
std::optional<Eigen::Vector3d> ShaftAxis(const ScenePyramid& scene, const FreeRotation& free,
                                         const ShaftAxisOptions& options = {});

}  // namespace fitgrasp
