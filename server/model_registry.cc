#include "server/model_registry.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"

#include "core/common/status_macros.h"
#include "core/geometry/mesh_io.h"
#include "core/gripper/gripper_yaml.h"
#include "core/planning/planner_overrides.h"
#include "server/sha256.h"

namespace fitgrasp::server {
namespace {

namespace fs = std::filesystem;

absl::StatusOr<std::string> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read '", path.string(), "'"));
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// A private folder under the system temp directory, removed with this object. LoadMesh reads
// files only, so uploaded meshes pass through it.
class ScratchFolder {
 public:
  static absl::StatusOr<std::unique_ptr<ScratchFolder>> Create() {
    std::string pattern = (fs::temp_directory_path() / "fitgrasp-gripper-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      return absl::InternalError("cannot create a scratch folder for the uploaded meshes");
    }
    return std::unique_ptr<ScratchFolder>(new ScratchFolder(pattern));
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  explicit ScratchFolder(fs::path path) : path_(std::move(path)) {}
  fs::path path_;
};

// The mesh's status with `from` (a scratch path) replaced by `name` in its message.
absl::Status Renamed(const absl::Status& status, const std::string& from, const std::string& name) {
  return absl::Status(status.code(), absl::StrReplaceAll(status.message(), {{from, name}}));
}

}  // namespace

absl::StatusOr<std::shared_ptr<const LoadedGripper>> LoadedGripper::Create(GripperSpec spec,
                                                                           GripperInfo info) {
  // Planner defaults with a bad name or value are refused now, not at the first plan.
  PlannerOptions check;
  FITGRASP_RETURN_IF_ERROR(ApplyGripperPlannerDefaults(spec, &check));
  FITGRASP_RETURN_IF_ERROR(Validate(check));
  FITGRASP_ASSIGN_OR_RETURN(GripperModel model, GripperModel::Create(std::move(spec)));
  info.name = model.name();
  info.description = model.spec().description;
  info.min_width = model.min_width();
  info.max_width = model.max_width();
  info.initial_width = model.initial_width();
  std::shared_ptr<LoadedGripper> loaded(new LoadedGripper(std::move(model), std::move(info)));
  FITGRASP_ASSIGN_OR_RETURN(GripperCollisionVolume volume,
                            GripperCollisionVolume::Create(loaded->model_));
  loaded->volume_.emplace(std::move(volume));
  return std::shared_ptr<const LoadedGripper>(std::move(loaded));
}

ModelRegistry::ModelRegistry(ModelRegistryOptions options) : options_(std::move(options)) {}

absl::Status ModelRegistry::LoadFolder(const std::string& folder) {
  if (folder.empty()) return absl::OkStatus();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    return absl::NotFoundError(absl::StrCat("gripper folder not found: '", folder, "'"));
  }
  std::set<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const fs::path yaml = entry.path() / "gripper.yaml";
    if (entry.is_directory() && fs::is_regular_file(yaml, ec)) files.insert(yaml);
  }
  for (const fs::path& yaml_path : files) {
    FITGRASP_ASSIGN_OR_RETURN(const std::string text, ReadFile(yaml_path));
    Sha256 hash;
    hash.Update(text);
    const fs::path base = yaml_path.parent_path();
    const MeshResolver resolver = [&](const std::string& path,
                                      double scale) -> absl::StatusOr<TriangleMesh> {
      const fs::path p = fs::path(path).is_absolute() ? fs::path(path) : base / path;
      FITGRASP_ASSIGN_OR_RETURN(const std::string bytes, ReadFile(p));
      hash.Update(bytes);
      return LoadMesh(p.string(), scale);
    };
    FITGRASP_ASSIGN_OR_RETURN(GripperSpec spec,
                              ParseGripperYaml(text, yaml_path.string(), resolver));
    GripperInfo info{.source = absl::StrCat("file:", yaml_path.string()),
                     .sha256 = hash.HexDigest()};
    auto loaded = LoadedGripper::Create(std::move(spec), std::move(info));
    if (!loaded.ok()) {
      return absl::Status(loaded.status().code(),
                          absl::StrCat(yaml_path.string(), ": ", loaded.status().message()));
    }
    std::lock_guard<std::mutex> lock(mu_);
    const std::string& name = (*loaded)->info().name;
    if (grippers_.count(name) > 0) {
      return absl::InvalidArgumentError(absl::StrCat(yaml_path.string(), ": gripper name '", name,
                                                     "' is used by ",
                                                     grippers_[name]->info().source));
    }
    grippers_[name] = *std::move(loaded);
  }
  return absl::OkStatus();
}

absl::StatusOr<GripperInfo> ModelRegistry::Register(
    const std::string& yaml, const std::map<std::string, std::string>& meshes, bool replace) {
  FITGRASP_ASSIGN_OR_RETURN(const std::unique_ptr<ScratchFolder> scratch, ScratchFolder::Create());
  Sha256 hash;
  hash.Update(yaml);
  std::set<std::string> used;
  int next_file = 0;
  const MeshResolver resolver = [&](const std::string& path,
                                    double scale) -> absl::StatusOr<TriangleMesh> {
    const auto it = meshes.find(path);
    if (it == meshes.end()) {
      std::vector<std::string> names;
      for (const auto& [name, bytes] : meshes) names.push_back(name);
      return absl::InvalidArgumentError(
          absl::StrCat("the YAML names mesh '", path, "' but the request's meshes have ",
                       names.empty() ? "no entries" : absl::StrJoin(names, ", ")));
    }
    used.insert(path);
    hash.Update(it->second);
    // A file name of our own (never the client's path), keeping the extension for the reader.
    const fs::path file =
        scratch->path() / absl::StrCat("mesh", next_file++, fs::path(path).extension().string());
    {
      std::ofstream out(file, std::ios::binary);
      out.write(it->second.data(), static_cast<std::streamsize>(it->second.size()));
      if (!out) return absl::InternalError("cannot write an uploaded mesh to the scratch folder");
    }
    auto mesh = LoadMesh(file.string(), scale);
    if (!mesh.ok())
      return Renamed(mesh.status(), file.string(), absl::StrCat("meshes[", path, "]"));
    return mesh;
  };
  FITGRASP_ASSIGN_OR_RETURN(GripperSpec spec,
                            ParseGripperYaml(yaml, "RegisterGripperRequest.yaml", resolver));
  for (const auto& [name, bytes] : meshes) {
    if (used.count(name) == 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("meshes[", name, "] is not named by the gripper YAML"));
    }
  }
  GripperInfo info{.source = "rpc", .sha256 = hash.HexDigest()};
  auto loaded = LoadedGripper::Create(std::move(spec), std::move(info));
  if (!loaded.ok()) {
    return absl::Status(loaded.status().code(),
                        absl::StrCat("RegisterGripperRequest: ", loaded.status().message()));
  }
  GripperInfo result = (*loaded)->info();
  FITGRASP_RETURN_IF_ERROR(Add(*std::move(loaded), replace));
  std::lock_guard<std::mutex> lock(mu_);
  result.is_default = result.name == DefaultLocked();
  return result;
}

absl::Status ModelRegistry::Add(std::shared_ptr<const LoadedGripper> gripper, bool replace) {
  std::lock_guard<std::mutex> lock(mu_);
  const std::string& name = gripper->info().name;
  const auto it = grippers_.find(name);
  if (it != grippers_.end()) {
    if (it->second->info().source != "rpc") {
      return absl::AlreadyExistsError(absl::StrCat("gripper '", name, "' is loaded from ",
                                                   it->second->info().source,
                                                   " and cannot be replaced by RPC"));
    }
    if (!replace) {
      return absl::AlreadyExistsError(
          absl::StrCat("gripper '", name, "' is already registered; set replace to overwrite it"));
    }
    it->second = std::move(gripper);
    return absl::OkStatus();
  }
  if (registered_ >= options_.max_registered_grippers) {
    return absl::ResourceExhaustedError(
        absl::StrCat("this server holds at most ", options_.max_registered_grippers,
                     " registered grippers (limits.max_registered_grippers)"));
  }
  ++registered_;
  grippers_[name] = std::move(gripper);
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<const LoadedGripper>> ModelRegistry::Find(
    const std::string& name) const {
  std::lock_guard<std::mutex> lock(mu_);
  const std::string key = name.empty() ? DefaultLocked() : name;
  if (key.empty()) {
    return absl::FailedPreconditionError(
        absl::StrCat("the request names no gripper and this server has no default gripper (",
                     grippers_.size(), " loaded); set PlanRequest.gripper"));
  }
  const auto it = grippers_.find(key);
  if (it == grippers_.end()) {
    std::vector<std::string> names;
    for (const auto& [n, g] : grippers_) names.push_back(n);
    return absl::NotFoundError(
        absl::StrCat("unknown gripper '", key,
                     "' (loaded: ", names.empty() ? "none" : absl::StrJoin(names, ", "), ")"));
  }
  return it->second;
}

std::vector<GripperInfo> ModelRegistry::List() const {
  std::lock_guard<std::mutex> lock(mu_);
  const std::string default_name = DefaultLocked();
  std::vector<GripperInfo> out;
  for (const auto& [name, g] : grippers_) {
    out.push_back(g->info());
    out.back().is_default = name == default_name;
  }
  return out;
}

int ModelRegistry::num_grippers() const {
  std::lock_guard<std::mutex> lock(mu_);
  return static_cast<int>(grippers_.size());
}

std::string ModelRegistry::default_gripper() const {
  std::lock_guard<std::mutex> lock(mu_);
  return DefaultLocked();
}

std::string ModelRegistry::DefaultLocked() const {
  if (!options_.default_gripper.empty()) {
    return grippers_.count(options_.default_gripper) > 0 ? options_.default_gripper : "";
  }
  return grippers_.size() == 1 ? grippers_.begin()->first : "";
}

ModelSlotInfo ModelRegistry::detector() const {
  return {.kind = "detector",
          .loaded = false,
          .status =
              "no detector in this build: explorer 'rcnn' is unavailable and 'auto' "
              "plans with 'baseline'"};
}

std::vector<std::string> ModelRegistry::explorers() const { return {"auto", "baseline"}; }

}  // namespace fitgrasp::server
