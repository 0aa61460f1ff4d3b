#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/sim/depth_image.h"
#include "core/sim/depth_renderer.h"
#include "core/sim/scene_description.h"

namespace fitgrasp {

/// Options for SimulateDepthSensor: a structured-light stereo sensor like the paper's Ensenso
/// N35 sets. Defaults give about 0.6 mm depth noise at 0.65 m.
struct DepthSensorOptions {
  /// Depth noise: z + N(0, sigma) with sigma = noise_k · z^2 (1/m; >= 0): stereo triangulation
  /// error grows with the square of the range.
  double noise_k = 1.5e-3;
  /// A pixel is on a depth edge when a 4-neighbour is `edge_threshold` metres farther or nearer,
  /// or has no return (> 0).
  double edge_threshold = 0.004;
  int edge_width_px = 1;      ///< Depth edges are widened by this many pixels (>= 0).
  double edge_dropout = 0.7;  ///< Probability that an edge pixel returns nothing, [0, 1].
  /// Surfaces seen at |cos(incidence)| below this return nothing (0.2 is about 78 deg), [0, 1).
  double grazing_cos = 0.2;
  double random_dropout = 0.003;  ///< Probability of a dropout anywhere, [0, 1].
  /// Distance of the stereo pair's second imager from the first along the camera's +x, metres
  /// (>= 0; 0 = off). The second imager verges on the median depth of the view; a point it
  /// cannot see has no stereo match and returns nothing (the shadow beside tall parts).
  double stereo_baseline = 0.10;
  double min_range = 0.15;  ///< Nearest working distance, metres (> 0).
  double max_range = 3.0;   ///< Farthest working distance, metres (> min_range).
  uint64_t seed = 1;        ///< Seed of the noise and dropouts.
};

/// Checks every field. Errors: kInvalidArgument naming the field and value.
absl::Status Validate(const DepthSensorOptions& options);

/// The depth image `camera` delivers for `items`: RenderDepth (each camera's own occlusion), then
/// stereo shadow, grazing, edge and random dropouts, range limits, Gaussian depth noise growing
/// with z^2, and quantisation to the camera's depth_scale (so the image round-trips through its
/// 16-bit PNG exactly). Deterministic for a given seed. Errors: kInvalidArgument for bad options
/// or a camera with a non-positive size, focal length or depth_scale.
absl::StatusOr<DepthImage> SimulateDepthSensor(const CameraDescription& camera,
                                               const std::vector<RenderItem>& items,
                                               const DepthSensorOptions& options = {});

}  // namespace fitgrasp
