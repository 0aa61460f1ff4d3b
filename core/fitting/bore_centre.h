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

/// Options of RimCentre. Lengths in metres.
struct RimCentreOptions {
  /// Top-face points are taken within radius + outer_band + search of the grasp's z_G axis ...
  double outer_band = 0.003;
  /// ... whose normals are within acos(this) of the approach, facing back along it (0.85: 32°).
  double min_normal_z = 0.85;
  /// They must fill at least this fraction of `sectors` sectors about z_G: a bore seen all
  /// round.
  int sectors = 24;
  double min_sector_fraction = 0.75;
  /// The rim's centre is sought within this of the grasp's axis (found at its end: none).
  double search = 0.0025;
  /// ... on a grid this fine, then on finer grids about its grid_starts best centres: the
  /// clearance has a local maximum in every gap between face points (refining the best of a
  /// 0.2 mm grid alone took one 0.8 mm off the axis, beside a gap in the face).
  double grid = 0.0002;
  int grid_starts = 10;
  /// The rim's radius must lie within [radius - this, radius + outer_band].
  double max_radius_shortfall = 0.001;
};

/// A bore's rim, in C.
struct BoreRim {
  Eigen::Vector3d centre_C;  ///< The rim circle's centre, on the top face's plane.
  Eigen::Vector3d axis_C;    ///< Into the bore: against the top face's mean normal.
  /// The grasp turned onto axis_C (the least turn of its approach) and moved across it onto
  /// the axis, at the grasp's own height.
  Eigen::Isometry3d X_CG;
  double radius = 0.0;  ///< The rim circle's.
  int sectors = 0;      ///< Sectors the top face fills about the grasp's axis.
};

/// Past the paper: a round bore's rim, the edge of the top face around it, in C. Of the scene's
/// level-0 points above the blades (z_G < z_top_G) within radius + outer_band + search of the
/// grasp's z_G axis, those facing back along the approach are the top face. The bore's axis is
/// against their mean normal; across it, the rim is the largest circle with none of them inside
/// (their sampling only ever ends outside the edge). On the 8 mm bore of a simulated gear lying
/// flat it stood 0.25 and 0.49 mm off the axis with radii 4.02 and 4.08 mm; circles fitted to each
/// sector's innermost point stood 0.38 and 0.58 mm off. Unlike BoreCentre it uses only measured
/// points: a small bore's wall is hardly in the cloud, and side completion stands its virtual wall
/// where the top face's sampling ends (on an 8 mm gear bore 0.5-1.0 mm off the axis, which pressed
/// one blade 0.75-0.9 mm into the wall). nullopt when the face fills too few sectors, the circle
/// stands at the end of the search, or its radius is off.
std::optional<BoreRim> RimCentre(const ScenePyramid& scene, const Eigen::Isometry3d& X_CG,
                                 double radius, double z_top_G,
                                 const RimCentreOptions& options = {});

}  // namespace fitgrasp
