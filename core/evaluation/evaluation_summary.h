#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/evaluation/grasp_evaluator.h"
#include "core/evaluation/grasp_lines.h"

namespace fitgrasp {

/// The grasps planned for one scene and their verdicts (same order, same size).
struct SceneEvaluation {
  std::string scene;  ///< The scene folder.
  std::vector<PlannedGrasp> grasps;
  std::vector<GraspVerdict> verdicts;
};

/// Aggregate figures over one or more evaluated scenes (docs/evaluation.md, "Summary").
struct EvaluationSummary {
  int scenes = 0;
  int grasps = 0;
  int successes = 0;
  int collisions = 0;           ///< Grasps colliding at the grasp pose.
  int approach_collisions = 0;  ///< Grasps free at the pose but colliding on approach/closing.
  double success_rate = 0.0;    ///< successes / grasps (0 without grasps).
  /// (collisions + approach_collisions) / grasps: any collision of the whole motion.
  double collision_rate = 0.0;
  double grasps_per_scene = 0.0;
  /// The best-ranked grasp of each scene (lowest `rank`, else the first line): how often it
  /// succeeds, over the scenes that have a grasp.
  int top1_scenes = 0;
  int top1_successes = 0;
  double top1_success_rate = 0.0;
  /// Mean per-finger contact area (m²) and mean fit error (m) over the grasps whose fingers
  /// both touch one object; `contact_grasps` counts them.
  int contact_grasps = 0;
  double mean_contact_area = 0.0;
  double mean_fit_error = 0.0;
  double mean_epsilon = 0.0;  ///< Mean Ferrari–Canny ε over the successes.
  double mean_seconds = 0.0;  ///< Mean evaluation time per grasp, s.
  /// Failures by reason category (the reason up to its first ':'), e.g. "collision" -> 3.
  std::map<std::string, int> failures;
};

/// Aggregates `evaluations` (any number of scenes).
EvaluationSummary Summarize(const std::vector<SceneEvaluation>& evaluations);

}  // namespace fitgrasp
