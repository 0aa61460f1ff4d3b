#include "core/collision/gripper_collision.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <utility>

#include "absl/strings/str_cat.h"

#include "core/collision/fcl_mesh.h"
#include "core/collision/winding_number.h"
#include "core/common/status_macros.h"
#include "core/geometry/mesh_primitives.h"

namespace fitgrasp {
namespace {

enum class Solid { kMesh, kBox, kCylinder };

// One part's FCL geometry and what the point test needs.
struct PartGeometry {
  std::shared_ptr<const fcl::CollisionGeometryd> geometry;
  Solid solid = Solid::kMesh;
  Eigen::Isometry3d X_GP = Eigen::Isometry3d::Identity();  // Fingers: at the reference width.
  Eigen::AlignedBox3d aabb_P;                              // Of mesh_P (or the exact solid).
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double length = 0.0;
};

Eigen::AlignedBox3d MeshBox(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (int i = 0; i < mesh.num_vertices(); ++i) box.extend(mesh.vertices.col(i));
  return box;
}

bool Overlap(const Eigen::Vector3d& min_a, const Eigen::Vector3d& max_a,
             const Eigen::Vector3d& min_b, const Eigen::Vector3d& max_b) {
  return (min_a.array() <= max_b.array()).all() && (min_b.array() <= max_a.array()).all();
}

}  // namespace

const char* GripperPartKindName(GripperPartKind kind) {
  switch (kind) {
    case GripperPartKind::kFinger:
      return "finger";
    case GripperPartKind::kPalm:
      return "palm";
    case GripperPartKind::kWrist:
      return "wrist";
  }
  return "unknown";
}

GripperPartMask MaskOf(GripperPartKind kind) {
  switch (kind) {
    case GripperPartKind::kFinger:
      return kFingerParts;
    case GripperPartKind::kPalm:
      return kPalmParts;
    case GripperPartKind::kWrist:
      return kWristParts;
  }
  return kAllGripperParts;
}

class GripperCollisionModel::Impl {
 public:
  GripperModel gripper;
  std::vector<GripperPart> parts;
  std::vector<PartGeometry> geometry;

  absl::Status AddMeshPart(GripperPartKind kind, int index, const std::string& name,
                           const TriangleMesh& mesh_P, const Eigen::Isometry3d& X_GP) {
    auto bvh = MakeFclMesh(mesh_P);
    if (!bvh.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("gripper part '", name, "': ", bvh.status().message()));
    }
    PartGeometry g;
    g.geometry = *std::move(bvh);
    g.solid = Solid::kMesh;
    g.X_GP = X_GP;
    g.aabb_P = MeshBox(mesh_P);
    geometry.push_back(std::move(g));
    parts.push_back({kind, index, name, mesh_P});
    return absl::OkStatus();
  }

  Eigen::Isometry3d PoseInG(int part, double width) const {
    const GripperPart& p = parts[part];
    if (p.kind == GripperPartKind::kFinger) return gripper.FingerOffset(p.index, width);
    return geometry[part].X_GP;
  }
};

absl::StatusOr<GripperCollisionModel> GripperCollisionModel::Create(const GripperModel& gripper) {
  auto impl = std::make_unique<Impl>(Impl{gripper, {}, {}});
  const GripperSpec& spec = gripper.spec();
  for (int f = 0; f < 2; ++f) {
    FITGRASP_RETURN_IF_ERROR(impl->AddMeshPart(
        GripperPartKind::kFinger, f, absl::StrCat("finger:", spec.fingers[f].name),
        spec.fingers[f].body, Eigen::Isometry3d::Identity()));
  }
  for (size_t i = 0; i < spec.palm_boxes.size(); ++i) {
    const GripperBox& box = spec.palm_boxes[i];
    const std::string name = absl::StrCat("palm:", box.name);
    if (!box.size.allFinite() || !(box.size.minCoeff() > 0.0)) {
      return absl::InvalidArgumentError(absl::StrCat("gripper part '", name, "': box size (",
                                                     box.size.x(), ", ", box.size.y(), ", ",
                                                     box.size.z(), ") must be positive"));
    }
    PartGeometry g;
    g.geometry = std::make_shared<const fcl::Boxd>(box.size);
    g.solid = Solid::kBox;
    g.X_GP = box.X_GB;
    g.box_size = box.size;
    g.aabb_P = Eigen::AlignedBox3d(-0.5 * box.size, 0.5 * box.size);
    impl->geometry.push_back(std::move(g));
    impl->parts.push_back(
        {GripperPartKind::kPalm, static_cast<int>(i), name, MakeBoxMesh(box.size)});
  }
  for (size_t i = 0; i < spec.palm_meshes.size(); ++i) {
    FITGRASP_RETURN_IF_ERROR(impl->AddMeshPart(
        GripperPartKind::kPalm, static_cast<int>(spec.palm_boxes.size() + i),
        absl::StrCat("palm:mesh_", i), spec.palm_meshes[i], Eigen::Isometry3d::Identity()));
  }
  for (size_t i = 0; i < spec.wrist_cylinders.size(); ++i) {
    const GripperCylinder& cylinder = spec.wrist_cylinders[i];
    const std::string name = absl::StrCat("wrist:", cylinder.name);
    if (!(cylinder.radius > 0.0) || !(cylinder.length > 0.0)) {
      return absl::InvalidArgumentError(absl::StrCat("gripper part '", name, "': cylinder radius ",
                                                     cylinder.radius, " and length ",
                                                     cylinder.length, " must be positive"));
    }
    PartGeometry g;
    g.geometry = std::make_shared<const fcl::Cylinderd>(cylinder.radius, cylinder.length);
    g.solid = Solid::kCylinder;
    g.X_GP = cylinder.X_GC;
    g.radius = cylinder.radius;
    g.length = cylinder.length;
    const Eigen::Vector3d half(cylinder.radius, cylinder.radius, 0.5 * cylinder.length);
    g.aabb_P = Eigen::AlignedBox3d(-half, half);
    GripperCylinder local = cylinder;
    local.X_GC = Eigen::Isometry3d::Identity();
    impl->geometry.push_back(std::move(g));
    impl->parts.push_back(
        {GripperPartKind::kWrist, static_cast<int>(i), name, MeshOfCylinder(local, 32)});
  }
  return GripperCollisionModel(std::move(impl));
}

GripperCollisionModel::GripperCollisionModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GripperCollisionModel::~GripperCollisionModel() = default;
GripperCollisionModel::GripperCollisionModel(GripperCollisionModel&&) noexcept = default;
GripperCollisionModel& GripperCollisionModel::operator=(GripperCollisionModel&&) noexcept = default;

const std::vector<GripperPart>& GripperCollisionModel::parts() const { return impl_->parts; }

Eigen::Isometry3d GripperCollisionModel::X_GP(int part, double width) const {
  FITGRASP_DEMAND(part >= 0 && part < num_parts());
  return impl_->PoseInG(part, width);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> GripperCollisionModel::PartAabb(
    int part, const Eigen::Isometry3d& X_WG, double width) const {
  FITGRASP_DEMAND(part >= 0 && part < num_parts());
  const Eigen::Isometry3d X_WP = X_WG * impl_->PoseInG(part, width);
  const Eigen::AlignedBox3d& box = impl_->geometry[part].aabb_P;
  Eigen::AlignedBox3d world;
  for (int c = 0; c < 8; ++c) {
    world.extend(X_WP * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return {world.min(), world.max()};
}

int GripperCollisionModel::FirstCollidingPart(const Eigen::Isometry3d& X_WG, double width,
                                              const fcl::CollisionObjectd& other,
                                              unsigned part_mask, int first) const {
  const fcl::AABBd& other_box = other.getAABB();
  const fcl::CollisionRequestd request(/*num_max_contacts=*/1, /*enable_contact=*/false);
  for (int part = first; part < num_parts(); ++part) {
    if ((MaskOf(impl_->parts[part].kind) & part_mask) == 0u) continue;
    const auto [min_W, max_W] = PartAabb(part, X_WG, width);
    if (!Overlap(min_W, max_W, other_box.min_, other_box.max_)) continue;
    fcl::CollisionResultd result;
    fcl::collide(impl_->geometry[part].geometry.get(), X_WG * impl_->PoseInG(part, width),
                 other.collisionGeometry().get(), other.getTransform(), request, result);
    if (result.isCollision()) return part;
  }
  return -1;
}

std::vector<int> GripperCollisionModel::CollidingParts(const Eigen::Isometry3d& X_WG, double width,
                                                       const fcl::CollisionObjectd& other,
                                                       unsigned part_mask) const {
  std::vector<int> hits;
  for (int part = FirstCollidingPart(X_WG, width, other, part_mask, 0); part >= 0;
       part = FirstCollidingPart(X_WG, width, other, part_mask, part + 1)) {
    hits.push_back(part);
  }
  return hits;
}

bool GripperCollisionModel::CollidesWith(const Eigen::Isometry3d& X_WG, double width,
                                         const fcl::CollisionObjectd& other,
                                         unsigned part_mask) const {
  return FirstCollidingPart(X_WG, width, other, part_mask, 0) >= 0;
}

std::vector<int> GripperCollisionModel::PartsContaining(const Eigen::Isometry3d& X_WG, double width,
                                                        const Eigen::Vector3d& p_WQ,
                                                        unsigned part_mask) const {
  std::vector<int> inside;
  for (int part = 0; part < num_parts(); ++part) {
    if ((MaskOf(impl_->parts[part].kind) & part_mask) == 0u) continue;
    const PartGeometry& g = impl_->geometry[part];
    const Eigen::Vector3d p_PQ = (X_WG * impl_->PoseInG(part, width)).inverse() * p_WQ;
    if (!g.aabb_P.contains(p_PQ)) continue;
    bool contained = true;  // Boxes: inside their AABB is inside.
    if (g.solid == Solid::kCylinder) {
      contained = p_PQ.head<2>().norm() <= g.radius;
    } else if (g.solid == Solid::kMesh) {
      contained = WindingNumber(impl_->parts[part].mesh_P, p_PQ) > 0.5;
    }
    if (contained) inside.push_back(part);
  }
  return inside;
}

}  // namespace fitgrasp
