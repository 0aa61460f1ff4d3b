#include "core/sim/object_model.h"

#include <cmath>
#include <filesystem>

#include "absl/strings/str_cat.h"

#include "core/geometry/mesh_io.h"
#include "core/geometry/point_cloud.h"
#include "core/sim/object_library.h"

namespace fitgrasp {

absl::StatusOr<SimObjectModel> LibraryObjectModel(const std::string& id) {
  absl::StatusOr<LibraryObject> object = MakeLibraryObject(id);
  if (!object.ok()) return object.status();
  return SimObjectModel{object->info.id, object->info.category, object->info.id, "",
                        std::move(object->mesh)};
}

absl::StatusOr<SimObjectModel> LoadUserObjectModel(const std::string& path, double unit_scale) {
  absl::StatusOr<TriangleMesh> mesh = LoadMesh(path, unit_scale);
  if (!mesh.ok()) return mesh.status();
  const double size = BoundingBox(mesh->vertices).Extent().maxCoeff();
  if (!(size >= 1e-3 && size <= 2.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("user mesh '", path, "' is ", size, " m across after unit scale ", unit_scale,
                     "; expected 0.001..2 m (is the unit scale right?)"));
  }
  if (SignedVolume(*mesh) < 0.0) *mesh = FlipWinding(*mesh);
  SimObjectModel model;
  model.name = std::filesystem::path(path).stem().string();
  model.category = "user";
  model.source = path;
  model.mesh = *std::move(mesh);
  return model;
}

Eigen::Vector3d MeshCentroid(const TriangleMesh& mesh) {
  double volume = 0.0, area = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(), surface = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices.col(t[0]);
    const Eigen::Vector3d b = mesh.vertices.col(t[1]);
    const Eigen::Vector3d c = mesh.vertices.col(t[2]);
    const double v = a.dot(b.cross(c)) / 6.0;  // Signed tetrahedron with the origin.
    volume += v;
    moment += v * (a + b + c) / 4.0;
    const double s = 0.5 * (b - a).cross(c - a).norm();
    area += s;
    surface += s * (a + b + c) / 3.0;
  }
  const double extent = mesh.vertices.cols() > 0 ? BoundingBox(mesh.vertices).Extent().norm() : 0;
  if (std::abs(volume) > 1e-6 * extent * extent * extent && volume > 0.0) return moment / volume;
  if (area > 0.0) return surface / area;
  return Eigen::Vector3d::Zero();
}

}  // namespace fitgrasp
