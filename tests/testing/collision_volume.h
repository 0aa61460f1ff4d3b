#pragma once

#include "core/planning/grasp_collision_checker.h"

namespace fitgrasp::testing {

/// The collision volume of DefaultGripper(), built once (tests that plan or check collisions).
const GripperCollisionVolume& DefaultVolume();

}  // namespace fitgrasp::testing
