#pragma once

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include <Eigen/Geometry>

namespace fitgrasp {

/// One grasp as `fitgrasp plan --json` prints it (docs/evaluation.md, "Grasp lines").
struct PlannedGrasp {
  int line = 0;  ///< 1-based line of the source it came from (for messages).
  /// Pose of the gripper frame G in the cloud frame C (the scene's cloud camera), rotation
  /// normalised.
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();
  double width = 0.0;  ///< Jaw width, m.
  /// Jaw width during the approach, m (the planner's `pregrasp_width`): wider than `width` for an
  /// external grip, narrower for an internal one. When absent the evaluator releases by
  /// GraspEvaluationOptions::approach_opening.
  std::optional<double> pregrasp_width;
  std::optional<double> fit_error;
  std::optional<bool> collision_free;
  std::optional<double> score;
  std::optional<int> rank;
  /// Name of the gripper that planned it (`fitgrasp plan` names it on every line; a tool set's
  /// lines name different ones).
  std::optional<std::string> gripper;
};

/// How far a quaternion's norm may be from 1 before the line is rejected (a planner bug, not
/// round-off: printed quaternions carry at least 6 digits).
inline constexpr double kQuaternionNormTolerance = 1e-3;

/// Parses JSON lines: one object per line with `position` [3], `quaternion_wxyz` [4] (norm
/// within kQuaternionNormTolerance of 1) and `width` (> 0), optionally `pregrasp_width`
/// (> 0), `fit_error`, `collision_free`, `score`, `rank`, `gripper` (a non-empty string); other
/// keys are ignored, blank lines and any object with a `summary` key are skipped. `source` names
/// the text in errors. Errors (kInvalidArgument) read "SOURCE:LINE: ..." and name the field: not
/// JSON, not an object, missing or non-numeric field, NaN (JSON null) or infinite value, wrong
/// array length, non-unit quaternion, width <= 0, pregrasp_width <= 0.
absl::StatusOr<std::vector<PlannedGrasp>> ParseGraspLines(const std::string& text,
                                                          const std::string& source);

/// Reads `path` ("-" = standard input) and parses it with ParseGraspLines. Errors: kNotFound for
/// a missing file, else as ParseGraspLines.
absl::StatusOr<std::vector<PlannedGrasp>> LoadGraspLines(const std::string& path);

}  // namespace fitgrasp
