#pragma once

#include <functional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/geometry/triangle_mesh.h"
#include "core/gripper/gripper_model.h"
#include "core/gripper/gripper_spec.h"

namespace fitgrasp {

/// Loads the mesh a gripper file names (path as written in the YAML, scaled by `unit_scale`).
using MeshResolver =
    std::function<absl::StatusOr<TriangleMesh>(const std::string& path, double unit_scale)>;

/// Parses a gripper description (format in docs/gripper-format.md) into a spec in the gripper
/// frame G. `source` names the text in errors (a file path or an RPC field). Every error is
/// kInvalidArgument (or the resolver's code) and reads "source:line:column: field 'a.b': ...".
absl::StatusOr<GripperSpec> ParseGripperYaml(const std::string& yaml_text,
                                             const std::string& source,
                                             const MeshResolver& resolve_mesh);

/// Reads `path` (a gripper YAML, or a folder holding gripper.yaml), resolves meshes relative to
/// its folder, and builds the model.
/// Errors: kNotFound (file), kInvalidArgument (content), naming the file and field.
absl::StatusOr<GripperModel> LoadGripper(const std::string& path,
                                         const GripperModelOptions& options = {});

/// `gripper` as a YAML file, a folder holding gripper.yaml, or the name of a shipped gripper
/// (grippers/NAME under DataPath, e.g. "default", "flat_pad"), loaded with LoadGripper.
/// Errors: kNotFound naming what was looked for, else as LoadGripper.
absl::StatusOr<GripperModel> LoadGripperByNameOrPath(const std::string& gripper,
                                                     const GripperModelOptions& options = {});

/// Writes `spec` to `folder` as gripper.yaml plus binary STL meshes, all in G (metres), so that
/// LoadGripper(folder + "/gripper.yaml") gives the same spec back. Creates the folder.
absl::Status SaveGripper(const GripperSpec& spec, const std::string& folder);

}  // namespace fitgrasp
