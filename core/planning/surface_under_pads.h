#pragma once

#include <functional>

#include "core/fitting/isf.h"
#include "core/fitting/scene_pyramid.h"
#include "core/gripper/gripper_model.h"

namespace fitgrasp {

/// Calls `visit(sample, point, along)` for every level-0 surface point under a level-0 contact
/// sample of `fit` (SeatFingers, AlignPadsToFaces): within `lateral_radius` of the sample's
/// normal line and within hypot(lateral_radius, max_depth) of the sample, its outward normal
/// within `max_normal_angle` of the sample's normal, reversed. `along` is the point's offset
/// along the sample's normal (toward the part), in the gripper frame: < 0 when the point lies
/// behind the contact face.
void ForEachPointUnderSamples(
    const GripperModel& gripper, const SceneLevel& surface, const IsfResult& fit,
    double lateral_radius, double max_depth, double max_normal_angle,
    const std::function<void(int sample, int point, double along)>& visit);

/// `fit` moved to X_CG and `width` (clamped into the stroke, width_at_limit set when it was
/// clamped) and re-scored there (RescoreMovedFit); `fit` itself when the moved pose has no
/// usable pairs.
IsfResult MovedFitOrKept(const GripperModel& gripper, const ScenePyramid& scene,
                         const IsfResult& fit, const Eigen::Isometry3d& X_CG, double width,
                         const IsfOptions& isf_options);

}  // namespace fitgrasp
