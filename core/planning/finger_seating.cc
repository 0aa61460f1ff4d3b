#include "core/planning/finger_seating.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "core/planning/surface_under_pads.h"

namespace fitgrasp {

absl::StatusOr<IsfResult> SeatFingers(const GripperModel& gripper, const ScenePyramid& scene,
                                      const IsfResult& fit, const IsfOptions& isf_options,
                                      const FingerSeatingOptions& options) {
  const SceneLevel& surface = scene.level(0);
  const ContactSamples& samples = gripper.contact_samples(0);
  // Per sample: how deep its face lies behind the surface under it.
  std::vector<double> deepest(static_cast<size_t>(samples.size()), 0.0);
  ForEachPointUnderSamples(gripper, surface, fit, options.lateral_radius, options.max_depth,
                           options.max_normal_angle, [&](int s, int, double along) {
                             if (along < 0.0) {
                               deepest[static_cast<size_t>(s)] =
                                   std::max(deepest[static_cast<size_t>(s)], -along);
                             }
                           });
  // Per finger (side −1, +1): the depths beyond the noise the sensor leaves along the approach.
  std::array<std::vector<double>, 2> depths;
  for (int s = 0; s < samples.size(); ++s) {
    const double depth = deepest[static_cast<size_t>(s)] -
                         options.noise_sigmas * options.noise * std::abs(samples.n_G(2, s));
    if (depth > 0.0) depths[samples.side(s) < 0 ? 0 : 1].push_back(depth);
  }
  std::array<double, 2> out = {0.0, 0.0};
  for (int f = 0; f < 2; ++f) {
    std::vector<double>& d = depths[static_cast<size_t>(f)];
    if (d.empty()) continue;
    const size_t k = std::min(
        d.size() - 1, static_cast<size_t>(options.outlier_share * static_cast<double>(d.size())));
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end(),
                     std::greater<>());
    out[static_cast<size_t>(f)] = d[k];
  }
  if (out[0] <= 0.0 && out[1] <= 0.0) return fit;
  // Each finger backs off the part: for an external grip finger −1 moves toward −y_G and
  // finger +1 toward +y_G (the jaws open), for an internal one the other way (they close).
  const double sign = gripper.release_sign();
  const double width = fit.width + sign * (out[0] + out[1]);
  Eigen::Isometry3d X_CG = fit.X_CG;
  X_CG.translation() += (sign * 0.5 * (out[1] - out[0])) * fit.X_CG.linear().col(1);
  return MovedFitOrKept(gripper, scene, fit, X_CG, width, isf_options);
}

}  // namespace fitgrasp
