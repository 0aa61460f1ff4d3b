#pragma once

#include <optional>

#include "absl/status/status.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/planning/grasp_collision_checker.h"
#include "core/planning/planning_scene.h"

namespace fitgrasp {

/// Options of CheckHiddenHalf.
struct HiddenHalfOptions {
  /// Off by default, and no shipped gripper turns it on (`fitgrasp plan --set hidden_half=1`,
  /// or `hidden_half: 1` in a gripper's planner section). The default grooves in the ten-gripper
  /// tool set, middle drops, plan seeds 1-3: 4248 -> 4261 of 4623 passing (the pipe coupling 84
  /// -> 98 of 120); but the default gripper alone on its own eight parts: 837 of 932 -> 819 of
  /// 926 (stepped shafts and the round tube), docs/planner.md, thirty-seventh entry.
  bool enabled = false;
  /// The circle is fitted to at least this many measured points between the fingers.
  int min_points = 30;
  /// ... and used only when its radial RMS is at most this, metres (the pipe coupling's stereo
  /// points on scene seed 14 fit at 0.62-0.86 mm) ...
  double max_rms = 0.0008;
  /// ... with a radius between these fractions of the jaw width (the fingers close across it;
  /// a box's flat top fits a circle 0.8 m wide, refused here) ...
  double min_radius_to_width = 0.35;
  double max_radius_to_width = 0.75;
  /// ... seen over at least this arc about its centre, rad (120°): the top of a part seen from
  /// above, both sides of its crown.
  double min_arc = 2.0943951023931953;
  /// ... with its centre within this fraction of the width of the grasp's mid-plane (across the
  /// jaw, y_G).
  double max_centre_offset = 0.2;
  /// Points up to this far outside the jaw width (|y_G| > width / 2) are part of the section,
  /// metres.
  double side_margin = 0.002;
  /// Mirrored points a finger must hold to collide (as CollisionCheckOptions::min_points).
  int min_hits = 3;
  /// Mirrored points this close to a contact face are contact, metres. Not the scene test's
  /// allowance, which grows to 5x the fit's residual and then covers the default fingertip's
  /// inner face below its groove (which ends 1.5 mm above the tip): the pipe coupling (scene
  /// seed 14, plan seed 3) passed 3 of 10 grasps with 1 mm, 9 of 10 with 0.5 mm.
  double contact_allowance = 0.0005;
};

/// kInvalidArgument naming the bad field.
absl::Status Validate(const HiddenHalfOptions& options);

/// A round (or symmetric) section fitted in the grasp's y-z plane.
struct RoundSection {
  Eigen::Vector2d centre_yz = Eigen::Vector2d::Zero();  ///< In G, metres.
  double radius = 0.0;                                  ///< Metres.
  double rms = 0.0;                                     ///< Radial RMS of the fit, metres.
  double arc = 0.0;                                     ///< Arc the points span, rad.
  int points = 0;
};

/// Fits a circle (algebraic, then geometric, trimmed of points off it by more than 3 RMS) to
/// the y-z coordinates of `points_G`. nullopt with fewer than 3 points or a degenerate fit.
std::optional<RoundSection> FitRoundSection(const Eigen::Matrix3Xd& points_G);

/// The fingers' extent in G: half their length along x_G, and their tips' largest z.
struct FingerExtent {
  double half_length = 0.0;
  double tip_z = 0.0;
};
FingerExtent FingerExtentOf(const GripperCollisionVolume& gripper);

/// The measured points between the fingers of a grasp at X_CG and `width` (within the fingers'
/// extent along x_G and above their tips, at most side_margin outside the jaw; side completion's
/// walls left out), in G, and the round section they fit.
struct SectionBetweenFingers {
  Eigen::Matrix3Xd points_G;
  RoundSection section;
};

/// The section when it meets `options`' criteria (min_points, max_rms, the radius to width,
/// min_arc, max_centre_offset; `enabled` is not looked at), else nullopt.
std::optional<SectionBetweenFingers> FindSectionBetweenFingers(const PlanningScene& scene,
                                                               const FingerExtent& extent,
                                                               const Eigen::Isometry3d& X_CG,
                                                               double width,
                                                               const HiddenHalfOptions& options);

/// Past the paper: the cameras see only the top of a part, and a round part's lower half, where
/// the fingertips close, holds no point; a groove fitted on a collared coupling's waist closes
/// its tips into the collars below their widest line (up to 1.2 mm on ground truth) and the
/// scene's collision test cannot see it. Where the measured points between the fingers (within
/// the fingers' extent along x_G) fit a round section (HiddenHalfOptions), the points above its
/// axis are mirrored below it (dropped under the support plane) and tested against the finger
/// bodies at `width`, excepting those within options.contact_allowance of a contact face. Returns
/// the first finger holding min_hits of them, phase "hidden"; collision-free when no section is
/// found.
CollisionVerdict CheckHiddenHalf(const GripperCollisionVolume& gripper, const PlanningScene& scene,
                                 const Eigen::Isometry3d& X_CG, double width,
                                 const HiddenHalfOptions& options);

}  // namespace fitgrasp
