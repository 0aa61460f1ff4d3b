#pragma once

#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <Eigen/Core>

#include "core/sim/scene_description.h"

namespace fitgrasp {

/// Options for MakeCameraRig: two depth cameras above the bin looking down into it from the two
/// long sides, like the paper's two stereo sets.
struct CameraRigOptions {
  int width = 640;          ///< Image width, pixels (16 .. 8192).
  int height = 480;         ///< Image height, pixels (16 .. 8192).
  double focal_px = 800.0;  ///< fx = fy, pixels (> 0); the principal point is the image centre.
  double height_above_floor = 0.65;  ///< Camera centres above the inner floor, metres (> 0).
  /// Each camera sits this far from the bin's centre line, one on -y and one on +y of the bin
  /// frame, metres (>= 0).
  double spread = 0.12;
  /// The point both cameras look at, bin frame, metres.
  Eigen::Vector3d target_B = Eigen::Vector3d(0.0, 0.0, 0.03);
  double depth_scale = 1e-4;  ///< Metres per 16-bit depth-PNG unit (> 0): 0.1 mm, 6.5 m range.
};

/// Checks every field. Errors: kInvalidArgument naming the field and value.
absl::Status Validate(const CameraRigOptions& options);

/// "camera_0" (on -y, the cloud frame) and "camera_1" (on +y), each with +z toward the target
/// and image +x along the bin's +x axis. Errors: kInvalidArgument for bad options or when a
/// camera does not see the bin (CheckCameraSeesBin).
absl::StatusOr<std::vector<CameraDescription>> MakeCameraRig(const BinDescription& bin,
                                                             const CameraRigOptions& options = {});

/// OK when the centre of the bin's inner floor lies in front of `camera` and projects inside its
/// image. Errors: kInvalidArgument ("camera 'camera_1' looks away from the bin: ...") naming the
/// camera and where the bin centre ends up.
absl::Status CheckCameraSeesBin(const CameraDescription& camera, const BinDescription& bin);

}  // namespace fitgrasp
