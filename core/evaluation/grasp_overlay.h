#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"

#include "core/evaluation/evaluation_summary.h"
#include "core/evaluation/ground_truth_scene.h"
#include "core/gripper/gripper_model.h"

namespace fitgrasp {

/// Options of DrawGraspOverlay.
struct GraspOverlayOptions {
  /// Depth (m) at the red end of the jet colormap; <= 0 takes the nearest valid pixel.
  double near_depth = 0.0;
  /// Depth (m) at the blue end; <= 0 takes the farthest valid pixel.
  double far_depth = 0.0;
  int line_thickness_px = 1;  ///< Outline thickness, pixels (1..10).
  bool labels = true;         ///< Write "index reason" beside each grasp (reason shortened).
};

/// Checks `options` (kInvalidArgument naming the field and value).
absl::Status Validate(const GraspOverlayOptions& options);

/// Draws every grasp of `evaluation` over the depth image of the scene's cloud camera (its
/// depth_png, shown in a jet colormap, no-return pixels black) and writes `png_path`: the outline
/// of each gripper part (fingers at the planned width, palm, wrist) projected with the camera's
/// intrinsics, green for a success and red for a failure, with the index and short reason.
/// Errors: kFailedPrecondition when the camera has no depth image, kNotFound when it is
/// missing, kInvalidArgument when it is not a 16-bit single-channel PNG of the camera's size or
/// for bad options, kInternal when `png_path` cannot be written.
absl::Status DrawGraspOverlay(const GroundTruthScene& scene, const GripperModel& gripper,
                              const SceneEvaluation& evaluation, const std::string& png_path,
                              const GraspOverlayOptions& options = {});

/// The same with each grasp drawn with its own gripper (a tool set's plan): `grippers[i]` for
/// verdict i. kInvalidArgument also when their counts differ or one is null.
absl::Status DrawGraspOverlay(const GroundTruthScene& scene,
                              const std::vector<const GripperModel*>& grippers,
                              const SceneEvaluation& evaluation, const std::string& png_path,
                              const GraspOverlayOptions& options = {});

}  // namespace fitgrasp
