#include "core/evaluation/mesh_surface_query.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

// Which feature of a triangle the closest point lies on.
enum class Feature { kFace, kVertex, kEdge };

struct TriangleHit {
  Eigen::Vector3d point;
  Feature feature = Feature::kFace;
  int index = 0;  // Vertex 0..2, or edge 0..2 (edge k joins vertex k and k+1 mod 3).
};

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5).
TriangleHit ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, Feature::kVertex, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, Feature::kVertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    return {a + d1 / (d1 - d3) * ab, Feature::kEdge, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, Feature::kVertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    return {a + d2 / (d2 - d6) * ac, Feature::kEdge, 2};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return {b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b), Feature::kEdge, 1};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return {a, Feature::kVertex, 0};  // Degenerate triangle.
  return {a + ab * (vb / sum) + ac * (vc / sum), Feature::kFace, 0};
}

double SquaredDistanceToBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d =
      (box.min() - p).cwiseMax(Eigen::Vector3d::Zero()).cwiseMax(p - box.max());
  return d.squaredNorm();
}

struct Node {
  Eigen::AlignedBox3d box;
  int left = -1;  // Children (internal node), or -1 for a leaf.
  int right = -1;
  int begin = 0;  // Leaf: range in the permuted triangle order.
  int end = 0;
};

constexpr int kLeafSize = 4;

}  // namespace

class MeshSurfaceQuery::Impl {
 public:
  TriangleMesh mesh;
  Eigen::AlignedBox3d bounds;
  std::vector<Eigen::Vector3d> face_normals;
  std::vector<Eigen::Vector3d> vertex_normals;               // Angle-weighted pseudonormals.
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals;  // Per triangle edge.
  std::vector<int> order;                                    // Triangle indices, tree order.
  std::vector<Node> nodes;

  void BuildPseudonormals() {
    const int n = mesh.num_triangles();
    face_normals.resize(n);
    vertex_normals.assign(mesh.num_vertices(), Eigen::Vector3d::Zero());
    std::map<std::pair<int, int>, Eigen::Vector3d> edge_sum;
    for (int t = 0; t < n; ++t) {
      face_normals[t] = TriangleNormal(mesh, t);
      const Eigen::Vector3i& tri = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const int i = tri[k];
        const Eigen::Vector3d e1 = mesh.vertices.col(tri[(k + 1) % 3]) - mesh.vertices.col(i);
        const Eigen::Vector3d e2 = mesh.vertices.col(tri[(k + 2) % 3]) - mesh.vertices.col(i);
        const double denominator = e1.norm() * e2.norm();
        const double angle =
            denominator > 0.0 ? std::acos(std::clamp(e1.dot(e2) / denominator, -1.0, 1.0)) : 0.0;
        vertex_normals[i] += angle * face_normals[t];
        const int j = tri[(k + 1) % 3];
        auto [it, inserted] =
            edge_sum.try_emplace({std::min(i, j), std::max(i, j)}, Eigen::Vector3d::Zero());
        it->second += face_normals[t];
      }
    }
    edge_normals.resize(n);
    for (int t = 0; t < n; ++t) {
      const Eigen::Vector3i& tri = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const int i = tri[k];
        const int j = tri[(k + 1) % 3];
        edge_normals[t][k] = edge_sum.at({std::min(i, j), std::max(i, j)});
      }
    }
  }

  Eigen::AlignedBox3d TriangleBox(int t) const {
    Eigen::AlignedBox3d box;
    for (int k = 0; k < 3; ++k) box.extend(mesh.vertices.col(mesh.triangles[t][k]));
    return box;
  }

  int Build(int begin, int end, const std::vector<Eigen::Vector3d>& centroids) {
    Node node;
    for (int i = begin; i < end; ++i) node.box.extend(TriangleBox(order[i]));
    const int index = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (end - begin <= kLeafSize) {
      nodes[index].begin = begin;
      nodes[index].end = end;
      return index;
    }
    Eigen::AlignedBox3d centre_box;
    for (int i = begin; i < end; ++i) centre_box.extend(centroids[order[i]]);
    int axis = 0;
    centre_box.sizes().maxCoeff(&axis);
    const int middle = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                     [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
    const int left = Build(begin, middle, centroids);
    const int right = Build(middle, end, centroids);
    nodes[index].left = left;
    nodes[index].right = right;
    return index;
  }

  // Best hit so far, as squared distance, triangle and feature.
  struct Best {
    double distance_squared = std::numeric_limits<double>::infinity();
    int triangle = -1;
    TriangleHit hit;
  };

  void Search(int node_index, const Eigen::Vector3d& p, Best* best) const {
    const Node& node = nodes[node_index];
    if (SquaredDistanceToBox(node.box, p) > best->distance_squared) return;
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const int t = order[i];
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const TriangleHit hit = ClosestOnTriangle(
            p, mesh.vertices.col(tri.x()), mesh.vertices.col(tri.y()), mesh.vertices.col(tri.z()));
        const double d2 = (hit.point - p).squaredNorm();
        if (d2 < best->distance_squared) *best = {d2, t, hit};
      }
      return;
    }
    // Visit the nearer child first so the farther one is pruned more often.
    const double dl = SquaredDistanceToBox(nodes[node.left].box, p);
    const double dr = SquaredDistanceToBox(nodes[node.right].box, p);
    if (dl <= dr) {
      Search(node.left, p, best);
      Search(node.right, p, best);
    } else {
      Search(node.right, p, best);
      Search(node.left, p, best);
    }
  }

  SurfacePoint Finish(const Eigen::Vector3d& p, const Best& best) const {
    SurfacePoint s;
    s.triangle = best.triangle;
    s.p_MC = best.hit.point;
    Eigen::Vector3d pseudonormal = face_normals[best.triangle];
    if (best.hit.feature == Feature::kVertex) {
      pseudonormal = vertex_normals[mesh.triangles[best.triangle][best.hit.index]];
    } else if (best.hit.feature == Feature::kEdge) {
      pseudonormal = edge_normals[best.triangle][best.hit.index];
    }
    const Eigen::Vector3d offset = p - s.p_MC;
    const double distance = std::sqrt(best.distance_squared);
    const bool inside = offset.dot(pseudonormal) < 0.0;
    s.signed_distance = inside ? -distance : distance;
    if (best.hit.feature == Feature::kFace) {
      s.n_M = face_normals[best.triangle];
    } else if (distance > 1e-9) {
      s.n_M = (inside ? -offset : offset) / distance;
    } else {
      s.n_M = pseudonormal.normalized();
    }
    return s;
  }
};

absl::StatusOr<MeshSurfaceQuery> MeshSurfaceQuery::Create(TriangleMesh mesh_M) {
  if (mesh_M.empty()) return absl::InvalidArgumentError("surface query of an empty mesh");
  if (!mesh_M.vertices.allFinite()) {
    return absl::InvalidArgumentError("surface query of a mesh with a non-finite vertex");
  }
  for (int t = 0; t < mesh_M.num_triangles(); ++t) {
    const Eigen::Vector3i& tri = mesh_M.triangles[t];
    if ((tri.array() < 0).any() || (tri.array() >= mesh_M.num_vertices()).any()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "triangle ", t, " indexes a vertex out of range [0, ", mesh_M.num_vertices(), ")"));
    }
  }
  auto impl = std::make_unique<Impl>();
  impl->mesh = std::move(mesh_M);
  for (int i = 0; i < impl->mesh.num_vertices(); ++i) {
    impl->bounds.extend(impl->mesh.vertices.col(i));
  }
  impl->BuildPseudonormals();
  const int n = impl->mesh.num_triangles();
  std::vector<Eigen::Vector3d> centroids(n);
  for (int t = 0; t < n; ++t) centroids[t] = impl->TriangleBox(t).center();
  impl->order.resize(n);
  std::iota(impl->order.begin(), impl->order.end(), 0);
  impl->nodes.reserve(2 * n / kLeafSize + 2);
  impl->Build(0, n, centroids);
  return MeshSurfaceQuery(std::move(impl));
}

MeshSurfaceQuery::MeshSurfaceQuery(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MeshSurfaceQuery::~MeshSurfaceQuery() = default;
MeshSurfaceQuery::MeshSurfaceQuery(MeshSurfaceQuery&&) noexcept = default;
MeshSurfaceQuery& MeshSurfaceQuery::operator=(MeshSurfaceQuery&&) noexcept = default;

SurfacePoint MeshSurfaceQuery::Closest(const Eigen::Vector3d& p_MQ) const {
  Impl::Best best;
  impl_->Search(0, p_MQ, &best);
  return impl_->Finish(p_MQ, best);
}

std::optional<SurfacePoint> MeshSurfaceQuery::ClosestWithin(const Eigen::Vector3d& p_MQ,
                                                            double max_distance) const {
  Impl::Best best;
  best.distance_squared = max_distance * max_distance;
  impl_->Search(0, p_MQ, &best);
  if (best.triangle < 0) return std::nullopt;
  return impl_->Finish(p_MQ, best);
}

bool MeshSurfaceQuery::Contains(const Eigen::Vector3d& p_MQ) const {
  return Closest(p_MQ).signed_distance < 0.0;
}

const TriangleMesh& MeshSurfaceQuery::mesh() const { return impl_->mesh; }
const Eigen::AlignedBox3d& MeshSurfaceQuery::bounds() const { return impl_->bounds; }

}  // namespace fitgrasp
