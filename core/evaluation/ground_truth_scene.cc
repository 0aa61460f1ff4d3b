#include "core/evaluation/ground_truth_scene.h"

#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"

#include "core/collision/fcl_mesh.h"
#include "core/geometry/mesh_io.h"
#include "core/sim/bin_model.h"

namespace fitgrasp {
namespace {

// Centre of mass of a closed mesh of uniform density (divergence theorem over the tetrahedra
// from the origin); the vertex mean when the mesh encloses no volume.
Eigen::Vector3d CentreOfMass(const TriangleMesh& mesh) {
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices.col(t.x());
    const Eigen::Vector3d b = mesh.vertices.col(t.y());
    const Eigen::Vector3d c = mesh.vertices.col(t.z());
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  const double scale = mesh.vertices.cwiseAbs().maxCoeff();
  if (std::abs(volume) > 1e-12 * scale * scale * scale) return moment / volume;
  return mesh.vertices.rowwise().mean();
}

}  // namespace

class GroundTruthScene::Impl {
 public:
  std::string folder;
  SceneDescription description;
  std::vector<SceneObstacle> obstacles;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<MeshSurfaceQuery> surfaces;

  absl::Status Add(SceneObstacle obstacle, TriangleMesh mesh_O) {
    auto bvh = MakeFclMesh(mesh_O);
    if (!bvh.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("scene '", folder, "': ", obstacle.name, ": ", bvh.status().message()));
    }
    obstacle.p_Wcom = obstacle.X_WO * CentreOfMass(mesh_O);
    const Eigen::Vector3d p_Ocom = obstacle.X_WO.inverse() * obstacle.p_Wcom;
    obstacle.radius = (mesh_O.vertices.colwise() - p_Ocom).colwise().norm().maxCoeff();
    for (int i = 0; i < mesh_O.num_vertices(); ++i) {
      obstacle.bounds_W.extend(obstacle.X_WO * mesh_O.vertices.col(i));
    }
    auto surface = MeshSurfaceQuery::Create(std::move(mesh_O));
    if (!surface.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("scene '", folder, "': ", obstacle.name, ": ", surface.status().message()));
    }
    objects.push_back(MakeFclObject(*std::move(bvh), obstacle.X_WO));
    surfaces.push_back(*std::move(surface));
    obstacles.push_back(std::move(obstacle));
    return absl::OkStatus();
  }

  absl::StatusOr<TriangleMesh> LoadSceneMesh(const std::string& relative,
                                             const std::string& what) const {
    const std::string path = (std::filesystem::path(folder) / relative).string();
    absl::StatusOr<TriangleMesh> mesh = LoadMesh(path);
    if (!mesh.ok()) {
      return absl::Status(mesh.status().code(), absl::StrCat("scene '", folder, "': ", what, ": ",
                                                             mesh.status().message()));
    }
    return mesh;
  }
};

absl::StatusOr<GroundTruthScene> GroundTruthScene::Load(const std::string& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    return absl::NotFoundError(absl::StrCat("scene folder not found: '", folder, "'"));
  }
  absl::StatusOr<SceneDescription> description =
      LoadSceneDescription((std::filesystem::path(folder) / "scene.json").string());
  if (!description.ok()) return description.status();
  return Create(*std::move(description), folder);
}

absl::StatusOr<GroundTruthScene> GroundTruthScene::Create(SceneDescription description,
                                                          const std::string& folder) {
  auto impl = std::make_unique<Impl>();
  impl->folder = folder;
  impl->description = std::move(description);
  const SceneDescription& d = impl->description;
  if (d.CloudCamera() == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat("scene '", folder, "': no camera named '",
                                                   d.cloud_frame,
                                                   "' (the cloud frame) in scene.json"));
  }
  for (const SceneObject& object : d.objects) {
    const std::string name = absl::StrCat("object_", object.id);
    absl::StatusOr<TriangleMesh> mesh = impl->LoadSceneMesh(object.mesh, name);
    if (!mesh.ok()) return mesh.status();
    absl::Status added =
        impl->Add({.name = name, .object_id = object.id, .mesh = object.mesh, .X_WO = object.X_WO},
                  *std::move(mesh));
    if (!added.ok()) return added;
  }
  absl::StatusOr<TriangleMesh> bin;
  if (d.bin.mesh.empty()) {
    if (absl::Status valid = ValidateBin(d.bin); !valid.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("scene '", folder, "': ", valid.message()));
    }
    bin = MakeBinMesh(d.bin);
  } else {
    bin = impl->LoadSceneMesh(d.bin.mesh, "bin");
    if (!bin.ok()) return bin.status();
  }
  absl::Status added = impl->Add(
      {.name = "bin", .object_id = -1, .is_bin = true, .mesh = d.bin.mesh, .X_WO = d.bin.X_WB},
      *std::move(bin));
  if (!added.ok()) return added;
  return GroundTruthScene(std::move(impl));
}

GroundTruthScene::GroundTruthScene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GroundTruthScene::~GroundTruthScene() = default;
GroundTruthScene::GroundTruthScene(GroundTruthScene&&) noexcept = default;
GroundTruthScene& GroundTruthScene::operator=(GroundTruthScene&&) noexcept = default;

const std::string& GroundTruthScene::folder() const { return impl_->folder; }
const SceneDescription& GroundTruthScene::description() const { return impl_->description; }
const CameraDescription& GroundTruthScene::cloud_camera() const {
  return *impl_->description.CloudCamera();
}
int GroundTruthScene::num_obstacles() const { return static_cast<int>(impl_->obstacles.size()); }
const SceneObstacle& GroundTruthScene::obstacle(int i) const { return impl_->obstacles.at(i); }
const fcl::CollisionObjectd& GroundTruthScene::collision_object(int i) const {
  return *impl_->objects.at(i);
}
const MeshSurfaceQuery& GroundTruthScene::surface(int i) const { return impl_->surfaces.at(i); }

}  // namespace fitgrasp
