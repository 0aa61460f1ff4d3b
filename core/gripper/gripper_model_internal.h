#pragma once

// Checks shared by GripperModel::Create and the gripper YAML parser, which reports their
// failures with the file, line and field they come from.

#include <cstdint>

#include "absl/status/statusor.h"

#include "core/geometry/point_cloud.h"
#include "core/gripper/gripper_spec.h"

namespace fitgrasp::internal {

inline constexpr double kMaxJawWidth = 1.0;           // m: wider is a millimetre file read as m.
inline constexpr double kMaxContactSpacing = 0.02;    // m
inline constexpr double kMaxContactAllowance = 0.01;  // m

/// Samples `finger.contact` at `spacing` (seeded by `seed`) and checks the result: at least 3
/// samples, normals pointing toward the part on average (−side·y for an external grip, +side·y
/// for an internal one). kInvalidArgument otherwise; the message names neither the gripper nor
/// the finger (callers add them).
absl::StatusOr<PointCloud> SampleContactFaces(const FingerSpec& finger, GripKind grip,
                                              double spacing, uint64_t seed);

}  // namespace fitgrasp::internal
