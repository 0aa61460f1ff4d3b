#pragma once

#include "absl/status/statusor.h"

#include "core/fitting/isf.h"
#include "core/fitting/scene_pyramid.h"
#include "core/gripper/gripper_model.h"

namespace fitgrasp {

/// Options of SeatFingers.
struct FingerSeatingOptions {
  /// A surface point lies under a contact sample when it is within this distance of the
  /// sample's normal line, metres (about the sample spacing).
  double lateral_radius = 0.001;
  /// Only surface points facing the finger count: their outward normal within this angle of
  /// the face's, reversed, radians (a top face's points next to the edge a pad stands at lie
  /// behind the pad by the wall's edge offset, yet are not what the pad closes on).
  double max_normal_angle = 1.0471975511965976;  // 60°
  /// Penetrations deeper than this are not looked for, metres.
  double max_depth = 0.004;
  /// The deepest share of a finger's penetrating samples is taken for noise and ignored.
  double outlier_share = 0.05;
  /// Depth noise of the cloud (σ, metres, along the sensor's rays, taken as the approach axis
  /// z_G): a sample's penetration counts only beyond noise_sigmas · σ · |n · z_G|. Pads facing
  /// across the approach (flat pads on a part's sides) see none of it; a groove pressing on a
  /// shaft's top sees all of it, and would otherwise be pushed off a perfect fit by the noise.
  double noise = 0.0;
  double noise_sigmas = 3.0;
};

/// Past the paper: a least-squares fit of a plane pad or a groove to a part of another shape
/// (a flat pad on a round spacer, a groove on a thinner shaft) sinks the contact faces into the
/// surface where it is closest, and the jaw would in fact stop where each finger first touches.
/// Backs each finger off the part along the jaw axis (outward for an external grip, inward for
/// an internal one) by its (robust) deepest penetration of the level-0 surface, so that the
/// grasp stands where the fingers touch, then re-scores the fit there (EvaluateFit). Returns
/// `fit` unchanged when nothing penetrates; a seated width beyond the stroke is clamped to it
/// and width_at_limit is set.
absl::StatusOr<IsfResult> SeatFingers(const GripperModel& gripper, const ScenePyramid& scene,
                                      const IsfResult& fit, const IsfOptions& isf_options,
                                      const FingerSeatingOptions& options = {});

}  // namespace fitgrasp
