#pragma once

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fitgrasp {

/// One planned grasp. Frames: C is the request cloud's frame, G the gripper frame.
struct GraspCandidate {
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();  ///< Gripper pose at the grasp.
  double width = 0.0;                                      ///< Fitted jaw width d, metres.
  double pregrasp_width = 0.0;                            ///< Jaw opening for the approach, metres.
  Eigen::Vector3d approach_C = Eigen::Vector3d::UnitZ();  ///< Approach direction (z_G in C).
  double approach_distance = 0.0;   ///< Straight approach checked free, metres.
  double fit_error = 0.0;           ///< ISF surface-fitting error E / pairs, m².
  double point_to_plane_rms = 0.0;  ///< Metres.
  double point_rms = 0.0;           ///< Metres.
  double normal_error = 0.0;        ///< Mean (1 + n̂·n_q), 0 = perfectly opposed.
  double coverage = 0.0;            ///< Contact samples in contact, 0..1.
  std::array<int, 2> correspondences = {0, 0};
  /// Fraction of the final fit's level-0 pairs whose scene point is virtual (a wall side
  /// completion stood under an edge the cameras saw), 0..1: how much of the fit is hypothesis.
  double virtual_support = 0.0;
  bool collision_free = true;  ///< Whole gripper, approach and closing checked free.
  bool reachable = true;       ///< Inside the approach cone and workspace.
  /// The approach also clear with the gripper shifted by CollisionCheckOptions::approach_margin
  /// either way across it; grasps without that margin rank after those with it.
  bool clear_approach = true;
  double score = 0.0;          ///< 0..1, higher is better; falls with point_to_plane_rms.
  int rank = -1;               ///< Position in the final best-first list (0 = best).
  int seed_index = -1;         ///< Which ISF start produced it.
  int region = -1;             ///< Explorer region (k-means cluster / detector box).
  int tool = 0;                ///< Which gripper of a tool set (PlanWithToolSet); 0 for one.
  double found_after_s = 0.0;  ///< Time since the request started.
  /// Turn about the fit's free rotation from its aligned member, or spin about the approach axis
  /// from the checked fit, rad (0: the fit itself). See PlannerOptions::free_rotation_tilt_step
  /// and free_rotation_spin_step.
  double family_tilt = 0.0;
  /// Slide along the fit's free translation (PlannerOptions::free_translation_slide_step), m
  /// (0: not slid).
  double family_slide = 0.0;
};

}  // namespace fitgrasp
