#pragma once

#include <vector>

namespace fitgrasp {

/// Where a grasp is tested on its way in: the straight approach back along −z_G, then the jaw
/// closing at the grasp. fitgrasp-eval sweeps the ground truth with it, and the planner sweeps
/// the bin model with it, so both test the same poses.
struct SweepSchedule {
  /// Offsets along −z_G from the grasp, metres: step, 2·step, … up to and ending at the
  /// approach distance (none for a distance of 0). The grasp itself (offset 0) is not listed.
  std::vector<double> approach_offsets;
  /// Jaw widths while closing, metres: from the open width toward the fitted width, each finger
  /// moving `step` at a time (width steps of 2·step), the open width first; the fitted width
  /// itself (tested at the grasp) is not listed. Empty when the jaw does not close.
  std::vector<double> closing_widths;
};

/// The schedule for a jaw opened to `open_width` that closes to `width`: `release_sign` is +1
/// for an external grip (opens wider), −1 for an internal one (opens narrower). A step that is
/// not a positive number gives an empty schedule; so does a jaw that would not close.
SweepSchedule MakeSweepSchedule(double approach_distance, double step, double open_width,
                                double width, double release_sign = 1.0);

}  // namespace fitgrasp
