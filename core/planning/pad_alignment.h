#pragma once

#include <numbers>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/fitting/isf.h"
#include "core/fitting/scene_pyramid.h"
#include "core/gripper/gripper_model.h"

namespace fitgrasp {

/// Options of AlignPadsToFaces. Lengths in metres, angles in radians.
struct PadAlignmentOptions {
  /// A surface point lies under a pad when it is within this distance of a contact sample's
  /// normal line (about the sample spacing) ...
  double lateral_radius = 0.001;
  /// ... and within this distance in front of or behind the pad's face.
  double max_depth = 0.004;
  /// Only points facing the pad count: their outward normal within this angle of the pad's,
  /// reversed (a top face's points beside the edge a pad stands at are not what it closes on).
  double max_normal_angle = std::numbers::pi / 3.0;  // 60°
  /// A finger's face is fitted only from at least this many points ...
  int min_points = 10;
  /// ... spread at least this far (standard deviation) along the face's narrower direction: a
  /// strip of points along one edge does not say how the face is turned. 1 mm admits the
  /// 5 mm-tall plate pads (a face as tall as the pad spreads 1.4 mm); 2 mm left them unturned.
  double min_spread = 0.001;
  /// ... and lying within this RMS of their least-squares plane (0 = any): the points under a
  /// pad on a round flange or a stem's top edge are no plane, and turning onto their tangent
  /// plane cost grasps (the flange nut 10 → 8 grasps, 5 passing, on the bench's drop); seating
  /// alone serves them.
  double max_face_rms = 0.0005;
  /// A fit whose pads would turn by more than this is left as it is (the points under them are
  /// then not the faces the fit was made on).
  double max_turn = 0.3490658503988659;  // 20°
};

/// kInvalidArgument naming the first bad field.
absl::Status Validate(const PadAlignmentOptions& options);

/// Whether each finger's contact face is one plane (all its level-0 sample normals within
/// 1° of each other), as AlignPadsToFaces needs.
bool HasFlatPads(const GripperModel& gripper);

/// Past the paper: ISF leaves flat pads a few degrees off the faces they fit (3–13° on the
/// flat sides of parts standing beside a bin wall): point-to-plane terms against noisy, edge-
/// blended normals do not pin a pad's turn within a face it covers. A rigid pad that is turned
/// against a flat face touches it first at one edge, and two such edges at opposite ends of
/// the jaw do not hold the part. So the points under each pad (the level-0 surface) get a
/// least-squares plane; the jaw is turned, about the middle of the two faces, until its pads
/// are parallel to the planes' mean (the bisector when the faces are not parallel); the width
/// becomes the planes' distance and the jaw is centred between them; the fit is re-scored
/// there (RescoreMovedFit). With one face found the jaw is turned onto it and its width is
/// kept. Returns `fit` unchanged when neither face is found, when the turn would exceed
/// max_turn, or when the moved fit has no usable pairs; a width beyond the stroke is clamped
/// and width_at_limit set. Errors: kInvalidArgument for bad options or a gripper whose
/// contact faces are not flat (HasFlatPads).
absl::StatusOr<IsfResult> AlignPadsToFaces(const GripperModel& gripper, const ScenePyramid& scene,
                                           const IsfResult& fit, const IsfOptions& isf_options,
                                           const PadAlignmentOptions& options = {});

}  // namespace fitgrasp
