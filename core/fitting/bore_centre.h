#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/fitting/scene_pyramid.h"

namespace fitgrasp {

/// Options of BoreCentre. Lengths in metres.
struct BoreCentreOptions {
  /// Wall points are those within this of the expected radius, across the approach.
  double radial_band = 0.002;
  /// ... and whose normals are within asin(this) of square to the approach (0.5: 30°).
  double max_normal_z = 0.5;
  int min_points = 20;  ///< Fewer wall points: no centre.
  /// At least min_points / 2 of them must lie within this angle of the chord (±x_G, rad, 45°),
  /// where the wall's position tells the axis's x: two short arcs where the blades touch (about
  /// ±y_G) fix the centre only along the jaw.
  double chord_angle = 0.7853981633974483;
  /// The fitted circle's radius must lie within this of the expected one.
  double max_radius_error = 0.001;
};

/// Past the paper: the axis of the round bore an internal grip stands in, as the point of the
/// grasp's x_G axis (along the blades' chord) it crosses, in C. The scene's level-0 points at
/// heights z_G in [z_min_G, z_max_G], within radial_band of `radius` from the grasp's z_G axis and
/// with normals across the approach are taken as the bore wall, and a circle is fitted to them
/// in the plane across the approach (algebraic least squares). Along the jaw (y_G) the blades,
/// touching opposite walls, already centre the grasp, so only the circle's x_G offset is used.
/// nullopt when there are too few points, too few of them near the chord, or the circle's
/// radius is off.
/// A two-blade fit holds a round bore at its chord as well as at its diameter: on an 18 mm bore
/// the blades opened to 17.85 mm (by the chord, 1.2 mm off the axis) and still touched the wall,
/// and spun about their own grasp point they pressed one blade 1.0-1.25 mm into it.
std::optional<Eigen::Vector3d> BoreCentre(const ScenePyramid& scene, const Eigen::Isometry3d& X_CG,
                                          double radius, double z_min_G, double z_max_G,
                                          const BoreCentreOptions& options = {});

}  // namespace fitgrasp
