#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// One cross-section of a stacked solid: radii sampled at the angles 2·pi·j/n (j = 0..n-1) about
/// +z, at height `z`. `outer` gives the outside; `inner` (empty, or the same size with every value
/// below `outer`) gives a through bore. Metres.
struct StackSection {
  double z = 0.0;
  std::vector<double> outer;
  std::vector<double> inner;
};

/// A closed, outward-oriented solid through `sections` (z non-decreasing): consecutive sections are
/// joined by quads at equal angles, so any star-shaped cross-section works (hexagon heads, gear
/// teeth, square tubes) and two sections at the same z make a shoulder. Solid stacks are capped
/// by fans to the axis; hollow stacks (every section has `inner`) by annuli, with the bore walls
/// facing the axis. Errors (kInvalidArgument): fewer than 2 sections, mismatched sample counts,
/// decreasing z, non-positive radii, an inner radius not below the outer, mixed solid/hollow.
absl::StatusOr<TriangleMesh> StackSections(const std::vector<StackSection>& sections);

/// `n` radii of a circle of radius `r`.
std::vector<double> CircleRadii(double r, int n);

/// `n` radii of a regular polygon with `sides` sides and across-flats distance `across_flats`,
/// with a flat facing +x (angle 0). Exact flats need `n` to be a multiple of 2·sides.
std::vector<double> PolygonRadii(double across_flats, int sides, int n);

/// `n` radii of a spur gear with `teeth` teeth of `module` (tip radius m(z+2)/2, root radius
/// m(z-2.5)/2, trapezoidal flanks), a tooth centred on +x. `n` should be a multiple of `teeth`.
std::vector<double> GearRadii(int teeth, double module, int n);

/// Points on a circular arc of radius `r` about `center` from angle `a0` to `a1` (rad), `n` + 1
/// points including both ends.
std::vector<Eigen::Vector2d> ArcPoints(const Eigen::Vector2d& center, double r, double a0,
                                       double a1, int n);

/// The counter-clockwise outline of a stroke of width `width` along the open polyline `path`
/// (flat ends, mitred joints): the offset curves at ±width/2. Valid while the path's radius of
/// curvature stays above width/2.
std::vector<Eigen::Vector2d> StrokeOutline(const std::vector<Eigen::Vector2d>& path, double width);

}  // namespace fitgrasp
