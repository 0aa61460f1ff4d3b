#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"

#include "core/gripper/gripper_spec.h"
#include "core/planning/grasp_planner.h"

namespace fitgrasp {

/// The planner options a request may override by name (the CLI's --set key=value and the RPC's
/// planner overrides use this one table): name, what it sets, and its unit.
struct PlannerOverrideInfo {
  std::string name;
  std::string description;
};

/// Every overridable option, in a fixed order.
const std::vector<PlannerOverrideInfo>& ListPlannerOverrides();

/// Sets option `name` to `value` in `options`. Integers must be whole numbers, booleans 0 or 1.
/// Errors: kInvalidArgument naming an unknown option (with the known ones) or a value out of
/// range. The whole options struct is validated again by the planner.
absl::Status ApplyPlannerOverride(const std::string& name, double value, PlannerOptions* options);

/// Parses "name=value" and applies it. Errors: kInvalidArgument naming the text.
absl::Status ApplyPlannerOverride(const std::string& assignment, PlannerOptions* options);

/// Applies the planner defaults a gripper file carries (GripperSpec::planner_defaults), in file
/// order. Call before a request's own overrides so that those win. Errors: kInvalidArgument
/// naming the file position, the gripper and the entry.
absl::Status ApplyGripperPlannerDefaults(const GripperSpec& gripper, PlannerOptions* options);

}  // namespace fitgrasp
