#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/gripper/gripper_model.h"
#include "core/planning/grasp_collision_checker.h"
#include "proto/convert/service_types.h"

namespace fitgrasp::server {

/// A gripper ready to plan with: the model and its collision volume, built once. Immutable and
/// shared by the plans that use it (a replaced gripper lives on until its last plan ends).
class LoadedGripper {
 public:
  /// Builds the model (GripperModel::Create) and the collision volume of `spec`.
  static absl::StatusOr<std::shared_ptr<const LoadedGripper>> Create(GripperSpec spec,
                                                                     GripperInfo info);

  const GripperModel& model() const { return model_; }
  const GripperCollisionVolume& volume() const { return *volume_; }
  const GripperInfo& info() const { return info_; }

  LoadedGripper(const LoadedGripper&) = delete;
  LoadedGripper& operator=(const LoadedGripper&) = delete;

 private:
  LoadedGripper(GripperModel model, GripperInfo info)
      : model_(std::move(model)), info_(std::move(info)) {}
  GripperModel model_;
  std::optional<GripperCollisionVolume> volume_;  // Points into model_: built after it, in place.
  GripperInfo info_;
};

/// Options of the model registry.
struct ModelRegistryOptions {
  /// Name of the gripper used when a request names none; empty = the only gripper when exactly
  /// one is loaded.
  std::string default_gripper = "default";
  int max_registered_grippers = 32;  ///< Grippers RegisterGripper may add, >= 0.
};

/// The models a server plans with: grippers (from its folder and from RegisterGripper) and the
/// slot of the learned explorer's detector. Thread-safe.
///
/// The detector slot is the seam for the RCNN explorer: this build loads no detector, so
/// detector() reports an empty slot, the "rcnn" explorer is refused with FAILED_PRECONDITION,
/// and "auto" plans with the baseline explorer.
class ModelRegistry {
 public:
  explicit ModelRegistry(ModelRegistryOptions options = {});

  /// Loads every `<folder>/<name>/gripper.yaml` (sub-folders in name order). Errors
  /// (kNotFound: no folder; kInvalidArgument: a bad gripper, a duplicate name) name the file.
  /// An empty `folder` loads nothing.
  absl::Status LoadFolder(const std::string& folder);

  /// Parses `yaml` (ParseGripperYaml), resolving each mesh path it names to `meshes[path]`
  /// (bytes of an .stl/.obj/.ply file), builds the gripper and adds it with source "rpc".
  /// Errors: kInvalidArgument (YAML, a missing, unreadable or unused mesh, bad geometry),
  /// kAlreadyExists (name taken, unless `replace` and it was registered by RPC),
  /// kResourceExhausted (max_registered_grippers reached).
  absl::StatusOr<GripperInfo> Register(const std::string& yaml,
                                       const std::map<std::string, std::string>& meshes,
                                       bool replace);

  /// The gripper named `name` (empty = the default). kNotFound names the known grippers;
  /// kFailedPrecondition when `name` is empty and there is no default.
  absl::StatusOr<std::shared_ptr<const LoadedGripper>> Find(const std::string& name) const;

  /// Every gripper, sorted by name (is_default set).
  std::vector<GripperInfo> List() const;
  int num_grippers() const;
  /// The default gripper's name, or empty.
  std::string default_gripper() const;

  /// The detector slot (empty in this build).
  ModelSlotInfo detector() const;
  /// Explorers that can run now: "baseline" and "auto" (and "rcnn" once a detector is loaded).
  std::vector<std::string> explorers() const;

 private:
  absl::Status Add(std::shared_ptr<const LoadedGripper> gripper, bool replace);
  std::string DefaultLocked() const;  // mu_ held.

  const ModelRegistryOptions options_;
  // Guards the members below. std::mutex rather than absl::Mutex: Debian's Abseil is built
  // without ThreadSanitizer annotations, so the server's TSan run could not see absl::Mutex.
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<const LoadedGripper>> grippers_;
  int registered_ = 0;
};

}  // namespace fitgrasp::server
