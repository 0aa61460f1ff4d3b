#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/fitting/isf.h"

namespace fitgrasp {

/// Past the paper: the translations a converged fit leaves free. A shaft in a groove slides
/// along its axis, flat pads on two parallel walls slide in the walls' plane; ISF stops wherever
/// its start put it, so one fit stands for a whole row (or patch) of equally good grasps.
struct FreeTranslationOptions {
  /// A translation is free when its point-to-plane stiffness (eigenvalue of Σ n nᵀ over the
  /// pairs) is at most this fraction of the stiffest one's. Two exact parallel planes give 0;
  /// the default gripper's grooves on a sampled 20 mm cylinder gave 0 along its axis and 0.19
  /// across it, along the approach.
  double max_ratio = 0.05;
};

/// Unit directions (scene frame) of the free translations of pairs `c`: eigenvectors of the
/// translational block Σ n_q n_qᵀ whose eigenvalue is at most `max_ratio` of the largest,
/// weakest first. Empty for fewer than 6 pairs or when nothing is constrained.
std::vector<Eigen::Vector3d> FindFreeTranslations(const Correspondences& c, double max_ratio);

/// FindFreeTranslations over the level-0 pairs of converged fit `fit`; empty if it has none.
std::vector<Eigen::Vector3d> FreeTranslationsOfFit(const GripperModel& gripper,
                                                   const ScenePyramid& scene, const IsfResult& fit,
                                                   const IsfOptions& isf = {},
                                                   const FreeTranslationOptions& options = {});

/// One slid copy of a fit: moved by `offset` (scene frame, m) and scored there.
struct SlidFit {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  IsfResult fit;
};

/// `fit` moved by every offset in `offsets` (scene frame) and rescored as it stands
/// (RescoreMovedFit, no polishing); members whose pose has no usable pairs are left out.
std::vector<SlidFit> SlideFit(const GripperModel& gripper, const ScenePyramid& scene,
                              const IsfResult& fit, const std::vector<Eigen::Vector3d>& offsets,
                              const IsfOptions& isf = {});

}  // namespace fitgrasp
