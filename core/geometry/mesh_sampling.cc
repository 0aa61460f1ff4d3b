#include "core/geometry/mesh_sampling.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "absl/strings/str_cat.h"

#include "core/geometry/voxel_filter.h"

namespace fitgrasp {

absl::StatusOr<PointCloud> SampleMeshSurface(const TriangleMesh& mesh,
                                             const MeshSamplingOptions& options) {
  if (!(options.spacing > 0.0) || !std::isfinite(options.spacing)) {
    return absl::InvalidArgumentError(
        absl::StrCat("mesh sampling spacing must be > 0 m, got ", options.spacing));
  }
  if (options.oversampling < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("mesh sampling oversampling must be >= 1, got ", options.oversampling));
  }
  if (mesh.empty()) return absl::InvalidArgumentError("cannot sample an empty mesh");
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    total += TriangleArea(mesh, t);
    cumulative[t] = total;
  }
  if (!(total > 0.0)) return absl::InvalidArgumentError("cannot sample a mesh of zero area");
  const double expected = total / (options.spacing * options.spacing);
  if (expected > 5e7) {
    return absl::InvalidArgumentError(
        absl::StrCat("mesh sampling would need ", expected, " points (area ", total,
                     " m^2 at spacing ", options.spacing, " m): is the mesh in millimetres?"));
  }
  const int candidates = std::max(1, static_cast<int>(std::ceil(expected * options.oversampling)));

  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  PointCloud dense;
  dense.points.resize(3, candidates);
  dense.normals.resize(3, candidates);
  for (int i = 0; i < candidates; ++i) {
    const double r = uniform(rng) * total;
    const int t = static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), r) -
                                   cumulative.begin());
    const int tri = std::min(t, mesh.num_triangles() - 1);
    const Eigen::Vector3i& f = mesh.triangles[tri];
    double u = uniform(rng);
    double v = uniform(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d a = mesh.vertices.col(f[0]);
    dense.points.col(i) = a + u * (mesh.vertices.col(f[1]) - a) + v * (mesh.vertices.col(f[2]) - a);
    dense.normals.col(i) = TriangleNormal(mesh, tri);
  }
  return SelectPoints(dense, VoxelThinIndices(dense.points, options.spacing));
}

}  // namespace fitgrasp
