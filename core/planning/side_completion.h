#pragma once

#include <numbers>

#include "core/geometry/plane_segmentation.h"
#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// Options of CompleteOccludedSides.
struct SideCompletionOptions {
  /// Off by default: on simulated single-part bins it made the groove gripper's grasps fail the
  /// ground-truth check more often (hex bar: 3 of 10 pass with it, 9 of 10 without). The
  /// flat-pad gripper (grippers/flat_pad) turns it on: its pads close on exactly those sides.
  bool enabled = false;
  /// Height-map cell on the support plane, metres: coarser than the point spacing, or sampling
  /// holes in a top face look like cliffs.
  double cell = 0.002;
  double min_step = 0.003;  ///< A height drop at least this tall gets a wall, metres.
  double spacing = 0.0015;  ///< Spacing of the virtual points down a wall, metres.
  /// A wall reaches at most this far below its edge, metres (0: down to the lower level). The
  /// wall is a guess that the side goes straight down; it grows less certain the farther it is
  /// from the edge the cameras saw (a V-pulley lying flat hides its groove under the rim).
  double max_depth = 0.0;
  /// An edge is sharp (its hidden side likely a vertical wall) when the normal of its top
  /// point is within this angle of "up"; silhouettes of round parts (normals already near
  /// horizontal) get no wall, since their hidden surface curves back in.
  double max_edge_tilt = std::numbers::pi / 6.0;  // 30°
  /// An edge point tilted more than max_edge_tilt, up to this, is still sharp when its face runs
  /// across the cliff rather than down into it: its normal's horizontal part at least
  /// end_edge_min_turn from the edge's outward direction. A hexagon lying on a flat has 60°
  /// faces whose ends are one plane with its top face's end; a shaft's end is a disc below the
  /// ends of its tilted flanks. Their silhouettes along the part (normal turned outward) still
  /// get no wall. Radians; max_edge_tilt or less turns this off. Ten-gripper tool set over the
  /// middle drops: 35.17 → 36.42 parts with ≥ 10 grasps, 91.2 → 92.4 % passing (docs/planner.md).
  double max_end_edge_tilt = 1.3089969389957472;      // 75°
  double end_edge_min_turn = std::numbers::pi / 3.0;  // 60°
  /// Beyond an edge, the wall goes down to the highest level seen within this many cells (the
  /// floor when none is seen). The cell right beyond must be empty or at least min_step lower:
  /// a cliff, not a curved surface falling away.
  int look_ahead_cells = 4;
  /// A face point is on the boundary when its face neighbours within this radius leave a gap
  /// of at least 90°, metres (about twice the point spacing).
  double boundary_radius = 0.003;
  /// Boundary points whose outward directions differ by more than this belong to different
  /// sides (a hex's sides turn 60°), radians.
  double max_edge_turn = std::numbers::pi / 4.0;  // 45°
  /// A wall lies on the line fitted through the boundary points (facing the same side) within
  /// this radius, metres, when they lie on a line within max_line_rms (else it keeps the
  /// boundary gap's direction) ...
  double edge_fit_radius = 0.004;
  /// ... or within this radius, tried first, under the same limit, metres: a wall
  /// along a straight edge then takes its direction from the edge's length, not from the few
  /// jittery points next to it (on a square tube 337 of 1300 side-wall points were more than 10°
  /// off, 48 with it).
  double long_edge_fit_radius = 0.010;
  /// ... or within this radius, tried before long_edge_fit_radius when larger, metres (0 = off).
  /// Off by default. 30 mm cuts the walls' turn on a thin wall's ragged edges from 2.5° to 0.9°
  /// on average (unit test), and on the tuning drops (tool set, scene seeds 11 / 14 / 15 / 17,
  /// plan seeds 1-3) it gave 4282 of 4618 grasps passing instead of 4248 of 4623, the target on
  /// all 12 runs instead of 10. But beside a wall (seeds 12 / 13 / 16) 2400 of 2700 instead of
  /// 2441 of 2755, with 235 part plans of >= 10 grasps instead of 244, and on two fresh middle
  /// drops (seeds 20 / 22, plan seed 1) 664 of 766 against 660 (docs/planner.md, thirty-ninth
  /// entry).
  double longest_edge_fit_radius = 0.0;
  double max_line_rms = 0.0006;  ///< Metres.
  /// ... moved out by this much, metres: the last point seen on a top face lies about half a
  /// sample spacing inside its edge.
  double edge_offset = 0.0005;
  /// A wall stands square to the face it hangs from. Where a long straight edge (its line fitted
  /// within long_edge_fit_radius or longest_edge_fit_radius) ends a face tilted by t across it, the
  /// wall leans in by tan(t) per metre of drop (out where t < 0), t clamped to ±max_wall_lean;
  /// 0 = walls always straight down. t is the median slope toward the cliff of the face's normals
  /// between lean_band_near and lean_band_far behind the edge, taken when |t| >= min_wall_lean, at
  /// least lean_min_points say it, min_lean_agreement of them lean its way (a face tilted less than
  /// its normals' noise splits about evenly), and the face keeps that slope, within
  /// max_lean_change, from lean_band_far to twice that (a pitched part, not a bevel along its edge:
  /// a chamfered nut's sides stand vertical). A bushing lying pitched 12° had its vertical end wall
  /// stand up to 3.7 mm outside its end face at the bottom (docs/planner.md, thirty-sixth entry).
  double min_wall_lean = 0.08726646259971647;  // 5°
  double max_wall_lean = 0.5235987755982988;   // 30°
  double lean_band_near = 0.0015;              ///< Metres.
  double lean_band_far = 0.006;                ///< Metres.
  int lean_min_points = 15;
  double min_lean_agreement = 0.8;
  double max_lean_change = 0.06;  ///< In slope (tan of the tilt).
};

/// Label of the virtual points in the returned cloud.
inline constexpr int32_t kVirtualPointLabel = -2;

/// Past the paper: seen from above, a bin is a height field over its support plane, and the
/// vertical sides of parts are grazing to every camera, so they are missing from the cloud (yet
/// the fingers close on exactly those sides). Where a visible top face ends at a sharp edge
/// above a drop of at least min_step, adds virtual points down the hidden side to the lower
/// level (the floor when nothing lower is seen), normals horizontal and outward. Input: points
/// with normals in C; `plane` the support plane (its normal is taken toward the sensor origin,
/// default the frame origin). `floor_beyond_extent`: the cloud holds no support-plane points
/// (a bin's contents, cut above its floor), so what lies past its outermost points is floor;
/// otherwise edges within the look-ahead of the cloud's border get no wall (what lies past a
/// cut cloud is unknown). Returns only the virtual points (label kVirtualPointLabel).
PointCloud CompleteOccludedSides(const PointCloud& cloud, const PlaneFit& plane,
                                 const SideCompletionOptions& options = {},
                                 bool floor_beyond_extent = false);

}  // namespace fitgrasp
