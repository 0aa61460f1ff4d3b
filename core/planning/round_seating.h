#pragma once

#include <optional>

#include "absl/status/status.h"
#include <Eigen/Geometry>

#include "core/fitting/isf.h"
#include "core/gripper/gripper_model.h"
#include "core/planning/hidden_half.h"
#include "core/planning/planning_scene.h"

namespace fitgrasp {

/// Options of SeatOnRoundSection.
struct RoundSeatingOptions {
  /// When the measured points between the fingers make a round section: HiddenHalfOptions'
  /// criteria (`enabled`, min_hits and contact_allowance are not looked at). The stereo
  /// points of the simulated pipe coupling fit their circle at 0.62-0.86 mm RMS.
  HiddenHalfOptions section = {.max_rms = 0.0012};
  /// Each face stops this far off the circle, metres: the circle's radius, fitted to noisy
  /// points over about half a turn, is off by tenths of a millimetre (11.7-12.7 mm on the pipe
  /// coupling's 12 and 13 mm sections), and a jaw planned a little wide still closes onto the
  /// part where one planned narrow sinks in.
  double clearance = 0.0003;
  /// Seated only where the faces first touch the circle within this of the grooves' deepest
  /// line (across the approach), metres: a part larger than the groove meets only its lips.
  double max_touch_height = 0.001;
  /// A centring move or a change of width larger than this is not believed, metres.
  double max_move = 0.003;
};

/// kInvalidArgument naming the bad field.
absl::Status Validate(const RoundSeatingOptions& options);

/// SeatOnRoundSection's max_descent when nothing limits it, metres.
inline constexpr double kNoDescentLimit = 1e9;

/// Past the paper: a groove fitted to the top of a round part the cameras see from above
/// stands where the visible points pull it, and seating it on those points (SeatFingers) has to
/// allow for their noise, which along the approach is the sensor's full depth noise (σ 0.92 mm
/// on the simulated stereo pair): grooves on the M12 bolts' 12 mm shanks closed at 13.1-13.9 mm
/// and rode their rims without force closure. Hundreds of points fit the section's circle far
/// better than any one of them lies. Where they fit one (FindSectionBetweenFingers), the grasp
/// is moved midway across the jaw and along the approach until the grooves' deepest line is
/// level with the circle's centre, but down the approach (+z_G) by at most `max_descent` metres
/// (the planner passes what keeps the fingertips clear of the floor: a pin's tips end 2.5 mm
/// above it under a 12 mm pin), and the jaw is set to the width at which the contact faces stand
/// options.clearance off the circle. Re-scored there (MovedFitOrKept). nullopt, and `fit` stays
/// as it is, for an internal grip, without a section, when the faces would first touch the
/// circle farther than options.max_touch_height from the deepest line (a part larger than the
/// groove meets its lips only: the 26 mm pipe coupling in the 20 mm grooves), or when the move
/// or the change of width exceeds options.max_move.
std::optional<IsfResult> SeatOnRoundSection(const GripperModel& gripper, const FingerExtent& extent,
                                            const PlanningScene& scene, const IsfResult& fit,
                                            const IsfOptions& isf_options,
                                            const RoundSeatingOptions& options = {},
                                            double max_descent = kNoDescentLimit);

}  // namespace fitgrasp
