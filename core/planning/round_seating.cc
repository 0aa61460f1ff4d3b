#include "core/planning/round_seating.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"

#include "core/planning/surface_under_pads.h"

namespace fitgrasp {

absl::Status Validate(const RoundSeatingOptions& options) {
  if (!(options.clearance >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("round_seating.clearance must be >= 0 m, got ", options.clearance));
  }
  if (!(options.max_touch_height >= 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "round_seating.max_touch_height must be >= 0 m, got ", options.max_touch_height));
  }
  if (!(options.max_move > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("round_seating.max_move must be > 0 m, got ", options.max_move));
  }
  HiddenHalfOptions section = options.section;
  section.min_hits = std::max(section.min_hits, 1);
  section.contact_allowance = std::max(section.contact_allowance, 0.0);
  absl::Status status = Validate(section);
  if (status.ok()) return status;
  std::string message(status.message());
  if (message.rfind("hidden_half.", 0) == 0) message.replace(0, 12, "round_seating.section.");
  return absl::InvalidArgumentError(message);
}

std::optional<IsfResult> SeatOnRoundSection(const GripperModel& gripper, const FingerExtent& extent,
                                            const PlanningScene& scene, const IsfResult& fit,
                                            const IsfOptions& isf_options,
                                            const RoundSeatingOptions& options,
                                            double max_descent) {
  if (gripper.grip() == GripKind::kInternal) return std::nullopt;
  const std::optional<SectionBetweenFingers> found =
      FindSectionBetweenFingers(scene, extent, fit.X_CG, fit.width, options.section);
  if (!found) return std::nullopt;
  const RoundSection& circle = found->section;
  // The samples at the reference width; side·y grows toward each finger's back.
  const ContactSamples& samples = gripper.contact_samples(0);
  const double reference = gripper.spec().reference_width;
  // The grooves' deepest line: the height of the samples farthest back, on both fingers.
  double back = -std::numeric_limits<double>::infinity();
  for (int s = 0; s < samples.size(); ++s) {
    back = std::max(back, samples.side(s) * samples.p_GP(1, s));
  }
  double z_sum = 0.0;
  int z_count = 0;
  for (int s = 0; s < samples.size(); ++s) {
    if (samples.side(s) * samples.p_GP(1, s) >= back - 1e-4) {
      z_sum += samples.p_GP(2, s);
      ++z_count;
    }
  }
  if (z_count == 0) return std::nullopt;
  const double deepest_z = z_sum / z_count;
  // Moved midway across the jaw, and along the approach until the deepest line is level with
  // the circle's centre, but down it no farther than `max_descent`: the circle's centre then
  // lies at (0, centre_z) in the moved frame. A sample at height z clears the circle when
  // side·y >= sqrt(r² − (z − centre_z)²), and at width w its side·y is its reference one plus
  // (w − reference) / 2.
  const double r = circle.radius;
  const double descent = std::min(circle.centre_yz.y() - deepest_z, max_descent);
  const double centre_z = circle.centre_yz.y() - descent;
  double width = -std::numeric_limits<double>::infinity();
  double touching_dz = 0.0;  // Height of the sample that sets the width, from the deepest line.
  for (int s = 0; s < samples.size(); ++s) {
    const double dz = samples.p_GP(2, s) - centre_z;
    if (std::abs(dz) >= r) continue;
    const double needed = std::sqrt(r * r - dz * dz) - samples.side(s) * samples.p_GP(1, s);
    const double w = reference + 2.0 * (needed + options.clearance);
    if (w > width) {
      width = w;
      touching_dz = samples.p_GP(2, s) - deepest_z;
    }
  }
  if (!std::isfinite(width)) return std::nullopt;
  // A part rounder than the groove meets it at the bottom; a larger one only at a lip, where a
  // jaw stopped at first touch has no force closure: the fit's own seating judges those.
  if (std::abs(touching_dz) > options.max_touch_height) return std::nullopt;
  const Eigen::Vector3d move_G(0.0, circle.centre_yz.x(), descent);
  if (move_G.norm() > options.max_move || std::abs(width - fit.width) > options.max_move) {
    return std::nullopt;
  }
  Eigen::Isometry3d X_CG = fit.X_CG;
  X_CG.translation() += fit.X_CG.linear() * move_G;
  return MovedFitOrKept(gripper, scene.pyramid(), fit, X_CG, width, isf_options);
}

}  // namespace fitgrasp
