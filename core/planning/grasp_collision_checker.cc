#include "core/planning/grasp_collision_checker.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

// AABB in C of `box_G` (a box in G) moved by X_CG, optionally swept back along −z_G by `sweep`.
AlignedBox PosedBounds(const AlignedBox& box_G, const Eigen::Isometry3d& X_CG, double sweep) {
  AlignedBox out;
  out.min.setConstant(std::numeric_limits<double>::infinity());
  out.max.setConstant(-std::numeric_limits<double>::infinity());
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d corner((i & 1) ? box_G.max.x() : box_G.min.x(),
                           (i & 2) ? box_G.max.y() : box_G.min.y(),
                           (i & 4) ? box_G.max.z() : box_G.min.z());
    for (const double s : {0.0, sweep}) {
      const Eigen::Vector3d p = X_CG * (corner - s * Eigen::Vector3d::UnitZ());
      out.min = out.min.cwiseMin(p);
      out.max = out.max.cwiseMax(p);
    }
  }
  return out;
}

AlignedBox Shifted(const AlignedBox& box, double dy) {
  AlignedBox out = box;
  out.min.y() += dy;
  out.max.y() += dy;
  return out;
}

double ContactDistance(const TriangleMesh& contact, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& f : contact.triangles) {
    best = std::min(best,
                    PointTriangleDistance(p, contact.vertices.col(f[0]), contact.vertices.col(f[1]),
                                          contact.vertices.col(f[2])));
  }
  return best;
}

}  // namespace

absl::StatusOr<GripperCollisionVolume> GripperCollisionVolume::Create(const GripperModel& gripper) {
  GripperCollisionVolume v;
  v.gripper_ = &gripper;
  const GripperSpec& spec = gripper.spec();
  auto add = [&](const std::string& name, int finger, const TriangleMesh& mesh,
                 const TriangleMesh* contact) -> absl::Status {
    auto volume = MeshVolume::Create(mesh);
    if (!volume.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("gripper '", spec.name, "' part '", name, "': ", volume.status().message()));
    }
    v.parts_.push_back({name, finger, *std::move(volume), contact});
    return absl::OkStatus();
  };
  for (int f = 0; f < 2; ++f) {
    absl::Status s =
        add("finger:" + spec.fingers[f].name, f, spec.fingers[f].body, &spec.fingers[f].contact);
    if (!s.ok()) return s;
  }
  for (const GripperBox& box : spec.palm_boxes) {
    if (absl::Status s = add("palm:" + box.name, -1, MeshOfBox(box), nullptr); !s.ok()) return s;
  }
  for (size_t i = 0; i < spec.palm_meshes.size(); ++i) {
    if (absl::Status s = add(absl::StrCat("palm:mesh", i), -1, spec.palm_meshes[i], nullptr);
        !s.ok()) {
      return s;
    }
  }
  for (const GripperCylinder& c : spec.wrist_cylinders) {
    if (absl::Status s = add("wrist:" + c.name, -1, MeshOfCylinder(c), nullptr); !s.ok()) return s;
  }
  auto solids = GripperCollisionModel::Create(gripper);
  if (!solids.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("gripper '", spec.name, "': ", solids.status().message()));
  }
  v.solids_ = std::make_shared<const GripperCollisionModel>(*std::move(solids));
  return v;
}

CollisionVerdict CheckFingersAgainst(const GripperCollisionVolume& gripper,
                                     const Eigen::Matrix3Xd& points_G, double width,
                                     double allowance, int needed, const std::string& phase) {
  const GripperModel& model = gripper.gripper();
  needed = std::max(1, needed);
  for (const GripperCollisionVolume::Part& part : gripper.parts()) {
    if (part.finger < 0) continue;
    const Eigen::Vector3d dy(0, model.FingerOffset(part.finger, width).translation().y(), 0);
    const AlignedBox& box = part.volume.bounds();
    int count = 0;
    for (Eigen::Index i = 0; i < points_G.cols(); ++i) {
      const Eigen::Vector3d p = points_G.col(i) - dy;
      if (!box.Contains(p) || !part.volume.Contains(p)) continue;
      if (part.contact != nullptr && ContactDistance(*part.contact, p) <= allowance) continue;
      if (++count >= needed) return {false, part.name, phase, static_cast<int>(i)};
    }
  }
  return {};
}

SceneCollisionChecker::SceneCollisionChecker(const Eigen::Matrix3Xd& points_C, double cell)
    : points_(points_C), cell_(cell) {
  bounds_ = BoundingBox(points_);
  if (points_.cols() == 0) return;
  dims_ = ((bounds_.Extent() / cell_).array().floor().cast<int>() + 1).matrix();
  const size_t cells = static_cast<size_t>(dims_.x()) * dims_.y() * dims_.z();
  std::vector<int> cell_of(static_cast<size_t>(points_.cols()));
  cell_start_.assign(cells + 1, 0);
  for (Eigen::Index i = 0; i < points_.cols(); ++i) {
    const Eigen::Vector3i c = ((points_.col(i) - bounds_.min) / cell_)
                                  .array()
                                  .floor()
                                  .cast<int>()
                                  .min((dims_.array() - 1));
    const int k = (c.z() * dims_.y() + c.y()) * dims_.x() + c.x();
    cell_of[static_cast<size_t>(i)] = k;
    ++cell_start_[static_cast<size_t>(k) + 1];
  }
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(static_cast<size_t>(points_.cols()));
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (Eigen::Index i = 0; i < points_.cols(); ++i) {
    order_[static_cast<size_t>(fill[static_cast<size_t>(cell_of[static_cast<size_t>(i)])]++)] =
        static_cast<int>(i);
  }
}

template <typename Visit>
bool SceneCollisionChecker::CountInBox(const AlignedBox& box, int needed, Visit&& visit,
                                       int* last) const {
  if (points_.cols() == 0) return false;
  const Eigen::Vector3d lo = box.min.cwiseMax(bounds_.min);
  const Eigen::Vector3d hi = box.max.cwiseMin(bounds_.max);
  if ((hi.array() < lo.array()).any()) return false;
  const Eigen::Vector3i c0 = ((lo - bounds_.min) / cell_).array().floor().cast<int>();
  const Eigen::Vector3i c1 =
      ((hi - bounds_.min) / cell_).array().floor().cast<int>().min(dims_.array() - 1);
  for (int z = c0.z(); z <= c1.z(); ++z) {
    for (int y = c0.y(); y <= c1.y(); ++y) {
      const int row = (z * dims_.y() + y) * dims_.x();
      for (int k = cell_start_[static_cast<size_t>(row + c0.x())];
           k < cell_start_[static_cast<size_t>(row + c1.x() + 1)]; ++k) {
        const int i = order_[static_cast<size_t>(k)];
        if (visit(i) && --needed <= 0) {
          *last = i;
          return true;
        }
      }
    }
  }
  return false;
}

bool SceneCollisionChecker::ApproachHits(const GripperCollisionVolume::Part& part,
                                         const Eigen::Isometry3d& X_CG, double dy_open,
                                         double distance, int needed, int* point) const {
  const Eigen::Isometry3d X_GC = X_CG.inverse();
  return CountInBox(
      PosedBounds(Shifted(part.volume.bounds(), dy_open), X_CG, distance), needed,
      [&](int i) {
        const Eigen::Vector3d p = X_GC * points_.col(i) - Eigen::Vector3d(0, dy_open, 0);
        return part.volume.ContainsSwept(p, distance);
      },
      point);
}

CollisionVerdict SceneCollisionChecker::CheckApproach(const GripperCollisionVolume& gripper,
                                                      const Eigen::Isometry3d& X_CG, double width,
                                                      const CollisionCheckOptions& options) const {
  const GripperModel& model = gripper.gripper();
  const double open_width = model.ApproachWidth(width, options.pregrasp_clearance);
  const int needed = std::max(1, options.min_points);
  const double m = options.approach_margin;
  const std::vector<Eigen::Vector3d> shifts =
      m > 0.0 ? std::vector<Eigen::Vector3d>{{m, 0, 0}, {-m, 0, 0}, {0, m, 0}, {0, -m, 0}}
              : std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero()};
  for (const GripperCollisionVolume::Part& part : gripper.parts()) {
    const double dy_open =
        part.finger >= 0 ? model.FingerOffset(part.finger, open_width).translation().y() : 0.0;
    int point = -1;
    for (const Eigen::Vector3d& d : shifts) {
      if (ApproachHits(part, X_CG * Eigen::Translation3d(d), dy_open, options.approach_distance,
                       needed, &point)) {
        return {false, part.name, "approach", point};
      }
    }
  }
  return {};
}

CollisionVerdict SceneCollisionChecker::Check(const GripperCollisionVolume& gripper,
                                              const Eigen::Isometry3d& X_CG, double width,
                                              const CollisionCheckOptions& options) const {
  const GripperModel& model = gripper.gripper();
  const double allowance = std::max(model.spec().contact_allowance, options.contact_allowance);
  const int needed = std::max(1, options.min_points);
  const double open_width = model.ApproachWidth(width, options.pregrasp_clearance);
  const Eigen::Isometry3d X_GC = X_CG.inverse();
  CollisionVerdict verdict;
  int point = -1;
  auto hit = [&](const std::string& part, const char* phase) {
    verdict = {false, part, phase, point};
    return verdict;
  };
  for (const GripperCollisionVolume::Part& part : gripper.parts()) {
    const double dy_fit =
        part.finger >= 0 ? model.FingerOffset(part.finger, width).translation().y() : 0.0;
    const double dy_open =
        part.finger >= 0 ? model.FingerOffset(part.finger, open_width).translation().y() : 0.0;
    // Fitted pose: inside the part, and (fingers) not within the allowance of a contact face.
    const AlignedBox grasp_box = PosedBounds(Shifted(part.volume.bounds(), dy_fit), X_CG, 0.0);
    if (CountInBox(
            grasp_box, needed,
            [&](int i) {
              const Eigen::Vector3d p = X_GC * points_.col(i) - Eigen::Vector3d(0, dy_fit, 0);
              if (!part.volume.Contains(p)) return false;
              return part.contact == nullptr || ContactDistance(*part.contact, p) > allowance;
            },
            &point)) {
      return hit(part.name, "grasp");
    }
    // Approach: swept back along −z_G, fingers opened.
    if (ApproachHits(part, X_CG, dy_open, options.approach_distance, needed, &point)) {
      return hit(part.name, "approach");
    }
    // Closing: fingers at intermediate widths between open and fitted. For an internal grip, a
    // point the fitted blade's contact face touches (within the allowance, as above) is the bore
    // wall the blade opens onto, not an obstacle (a nut's noisy bore wall, 1.4-1.9 mm inside the
    // fitted blades, failed 5 of 9 spun members here). An external grip keeps every point: on
    // the 40 single-object scenes exempting them too gave 227 grasps, 193 passing ground truth,
    // instead of 222 and 198.
    if (part.finger < 0) continue;
    const bool opens_onto_contact = part.contact != nullptr && model.grip() == GripKind::kInternal;
    for (int k = 1; k <= options.closing_steps; ++k) {
      const double w = open_width + (width - open_width) * k / (options.closing_steps + 1.0);
      const double dy = model.FingerOffset(part.finger, w).translation().y();
      if (CountInBox(
              PosedBounds(Shifted(part.volume.bounds(), dy), X_CG, 0.0), needed,
              [&](int i) {
                const Eigen::Vector3d p_G = X_GC * points_.col(i);
                if (!part.volume.Contains(p_G - Eigen::Vector3d(0, dy, 0))) return false;
                return !opens_onto_contact ||
                       ContactDistance(*part.contact, p_G - Eigen::Vector3d(0, dy_fit, 0)) >
                           allowance;
              },
              &point)) {
        return hit(part.name, "closing");
      }
    }
  }
  return verdict;
}

}  // namespace fitgrasp
