#include "tests/core/sim/fcl_oracle.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <limits>
#include <memory>

#include "absl/strings/str_cat.h"

#include "tests/core/sim/mesh_oracles.h"

namespace fitgrasp::testing {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> MakeBvh(const TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> v;
  for (int i = 0; i < mesh.num_vertices(); ++i) v.push_back(mesh.vertices.col(i));
  std::vector<fcl::Triangle> t;
  for (const Eigen::Vector3i& f : mesh.triangles) t.emplace_back(f[0], f[1], f[2]);
  auto bvh = std::make_shared<Bvh>();
  bvh->beginModel();
  bvh->addSubModel(v, t);
  bvh->endModel();
  return bvh;
}

std::vector<fcl::CollisionObjectd> MakeObjects(const std::vector<PlacedMesh>& bodies) {
  std::vector<fcl::CollisionObjectd> objects;
  for (const PlacedMesh& b : bodies) objects.emplace_back(MakeBvh(*b.mesh), b.X_WM);
  return objects;
}

// True when some vertex of `a` (in W) lies inside `b`.
bool VertexInside(const PlacedMesh& a, const PlacedMesh& b) {
  const Eigen::Matrix3Xd p_B = b.X_WM.inverse() * (a.X_WM * a.mesh->vertices);
  const Eigen::Vector3d lo = b.mesh->vertices.rowwise().minCoeff();
  const Eigen::Vector3d hi = b.mesh->vertices.rowwise().maxCoeff();
  const int step = std::max(1, static_cast<int>(p_B.cols()) / 64);
  for (Eigen::Index i = 0; i < p_B.cols(); i += step) {
    const Eigen::Vector3d p = p_B.col(i);
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
    if (PointInMesh(*b.mesh, p)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> FindInterpenetrations(const std::vector<PlacedMesh>& bodies) {
  std::vector<fcl::CollisionObjectd> objects = MakeObjects(bodies);
  std::vector<std::string> found;
  for (size_t i = 0; i < bodies.size(); ++i) {
    for (size_t j = i + 1; j < bodies.size(); ++j) {
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      fcl::collide(&objects[i], &objects[j], request, result);
      if (result.isCollision()) {
        found.push_back(absl::StrCat(i, " x ", j, ": triangles intersect"));
      } else if (VertexInside(bodies[i], bodies[j]) || VertexInside(bodies[j], bodies[i])) {
        found.push_back(absl::StrCat(i, " x ", j, ": one inside the other"));
      }
    }
  }
  return found;
}

double DistanceToOthers(const std::vector<PlacedMesh>& bodies, int i) {
  std::vector<fcl::CollisionObjectd> objects = MakeObjects(bodies);
  double best = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < bodies.size(); ++j) {
    if (static_cast<int>(j) == i) continue;
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&objects[i], &objects[j], request, result);
    best = std::min(best, result.min_distance);
  }
  return best;
}

}  // namespace fitgrasp::testing
