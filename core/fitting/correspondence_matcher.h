#pragma once

#include <array>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "core/fitting/scene_pyramid.h"

namespace fitgrasp {

/// Options of the correspondence filter (ISF-NOTES §2). Angles in radians.
struct CorrespondenceOptions {
  /// Keep a pair only if finger and object normals are at least this far apart (face each other).
  double min_normal_angle = 0.75 * std::numbers::pi;  // 135°
  /// Antipodal filter: a finger's pair survives only if its object normal is at least this far
  /// from the other finger's mean object normal; afterwards the two means must be too.
  /// ISF-NOTES suggests 135°, but parts seen from above show only their upper quadrants: at a
  /// correct groove grasp on a round part the two patches' normals are 90–120° apart, and 135°
  /// rejected every ground-truth grasp of a simulated light-clutter bin (6 of 6). 90° still
  /// rejects both fingers on one face (normals ~0° apart).
  double min_antipodal_angle = 0.5 * std::numbers::pi;  // 90°
  /// Distance gate, per finger: drop pairs farther than max(gate_voxels · voxel,
  /// gate_median · that finger's median pair distance).
  double gate_voxels = 3.0;
  double gate_median = 2.5;
  /// Fewer surviving pairs than this (or a finger without any) rejects the seed.
  int min_pairs = 4;
  /// A finger sample "touches" the surface when it faces its nearest point within this
  /// distance, metres; 0 = max(1.5 · scene voxel, 1 mm). Coverage counts touching samples.
  double contact_distance = 0.0;
};

/// Why matching could not give a usable set of pairs.
enum class MatchStatus {
  kOk,
  kTooFewPairs,           ///< Fewer than min_pairs pairs survived the filters.
  kFingerWithoutContact,  ///< One finger has no pair left.
  kNotAntipodal,          ///< The fingers' contact patches do not face opposite ways.
};

/// Surviving finger-sample / object-point pairs, one per column, in the scene frame.
struct Correspondences {
  Eigen::Matrix3Xd p;                      ///< Finger sample positions p̂.
  Eigen::Matrix3Xd n_f;                    ///< Finger sample normals n̂ (toward the part).
  Eigen::Matrix3Xd q;                      ///< Matched object points.
  Eigen::Matrix3Xd n_q;                    ///< Their normals (out of the object).
  Eigen::VectorXd side;                    ///< Finger side of each pair, −1 or +1.
  std::vector<int> sample_index;           ///< Column of the finger sample in the matcher's input.
  std::vector<int> scene_index;            ///< Index of the object point in the scene level.
  std::array<int, 2> per_finger = {0, 0};  ///< Pairs on side −1 and side +1.
  /// Finger samples touching the surface (facing, within contact_distance), per finger,
  /// counted before duplicates are removed: how much of each fingertip is in contact.
  std::array<int, 2> touching = {0, 0};
  MatchStatus status = MatchStatus::kOk;
  int size() const { return static_cast<int>(p.cols()); }
};

/// Alg. 1 lines 8–9: nearest neighbour of every finger sample (positions `p_C`, normals `n_C`,
/// sides `side`, all in the scene frame C) in `scene`, then the normal filter, the duplicate
/// filter (one finger sample per object point, the closest), the per-finger distance gate, the
/// antipodal filter, the pair count and the final antipodal test. Thread-safe (reads `scene`).
Correspondences MatchCorrespondences(const Eigen::Matrix3Xd& p_C, const Eigen::Matrix3Xd& n_C,
                                     const Eigen::VectorXd& side, const SceneLevel& scene,
                                     const CorrespondenceOptions& options = {});

}  // namespace fitgrasp
