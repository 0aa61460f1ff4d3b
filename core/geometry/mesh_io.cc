#include "core/geometry/mesh_io.h"

#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

namespace fitgrasp {

absl::StatusOr<TriangleMesh> LoadMesh(const std::string& path, double unit_scale) {
  if (!(unit_scale > 0.0) || !std::isfinite(unit_scale)) {
    return absl::InvalidArgumentError(
        absl::StrCat("mesh unit scale must be a positive number, got ", unit_scale));
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return absl::NotFoundError(absl::StrCat("mesh file not found: '", path, "'"));
  }
  const std::string ext = absl::AsciiStrToLower(std::filesystem::path(path).extension().string());
  if (ext != ".stl" && ext != ".obj" && ext != ".ply") {
    return absl::InvalidArgumentError(absl::StrCat("unsupported mesh extension '", ext, "' for '",
                                                   path, "' (use .stl, .obj, .ply)"));
  }
  pcl::PolygonMesh polygon_mesh;
  if (pcl::io::loadPolygonFile(path, polygon_mesh) <= 0 || polygon_mesh.polygons.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("could not read any triangle from mesh '", path, "'"));
  }
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(polygon_mesh.cloud, xyz);
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(xyz.size()));
  for (size_t i = 0; i < xyz.size(); ++i) {
    const Eigen::Vector3d p = xyz[i].getVector3fMap().cast<double>() * unit_scale;
    if (!p.allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat("mesh '", path, "' has a non-finite vertex at index ", i));
    }
    mesh.vertices.col(static_cast<Eigen::Index>(i)) = p;
  }
  const int nv = mesh.num_vertices();
  for (const pcl::Vertices& poly : polygon_mesh.polygons) {
    const auto& v = poly.vertices;
    for (size_t k = 2; k < v.size(); ++k) {
      const Eigen::Vector3i f(static_cast<int>(v[0]), static_cast<int>(v[k - 1]),
                              static_cast<int>(v[k]));
      if ((f.array() < 0).any() || (f.array() >= nv).any()) {
        return absl::InvalidArgumentError(
            absl::StrCat("mesh '", path, "' has a face with a vertex index out of range"));
      }
      mesh.triangles.push_back(f);
    }
  }
  const double extent =
      (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).maxCoeff();
  mesh = WeldVertices(mesh, std::max(extent * 1e-9, 1e-12));
  if (mesh.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("mesh '", path, "' has only degenerate triangles"));
  }
  return mesh;
}

absl::Status SaveMeshStl(const std::string& path, const TriangleMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> xyz;
  xyz.resize(static_cast<size_t>(mesh.num_vertices()));
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    xyz[static_cast<size_t>(i)].getVector3fMap() = mesh.vertices.col(i).cast<float>();
  }
  pcl::PolygonMesh polygon_mesh;
  pcl::toPCLPointCloud2(xyz, polygon_mesh.cloud);
  for (const Eigen::Vector3i& f : mesh.triangles) {
    pcl::Vertices v;
    v.vertices = {static_cast<pcl::index_t>(f[0]), static_cast<pcl::index_t>(f[1]),
                  static_cast<pcl::index_t>(f[2])};
    polygon_mesh.polygons.push_back(v);
  }
  if (!pcl::io::savePolygonFileSTL(path, polygon_mesh, /*binary_format=*/true)) {
    return absl::InternalError(absl::StrCat("could not write STL file '", path, "'"));
  }
  return absl::OkStatus();
}

}  // namespace fitgrasp
