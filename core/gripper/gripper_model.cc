#include "core/gripper/gripper_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "absl/strings/str_cat.h"

#include "core/common/status_macros.h"
#include "core/geometry/mesh_primitives.h"
#include "core/geometry/mesh_sampling.h"
#include "core/geometry/voxel_filter.h"
#include "core/gripper/gripper_model_internal.h"

namespace fitgrasp {
namespace {

absl::Status ValidateWidths(const GripperSpec& spec) {
  const bool finite = std::isfinite(spec.min_width) && std::isfinite(spec.max_width) &&
                      std::isfinite(spec.initial_width) && std::isfinite(spec.reference_width);
  if (!finite || !(spec.min_width > 0.0) || !(spec.min_width <= spec.initial_width) ||
      !(spec.initial_width <= spec.max_width)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "gripper '", spec.name, "': width must satisfy 0 < min <= initial <= max, got min=",
        spec.min_width, " initial=", spec.initial_width, " max=", spec.max_width));
  }
  if (spec.max_width > internal::kMaxJawWidth) {
    return absl::InvalidArgumentError(absl::StrCat("gripper '", spec.name, "': width.max ",
                                                   spec.max_width,
                                                   " m is over 1 m: is the file in millimetres?"));
  }
  if (!(spec.reference_width > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "gripper '", spec.name, "': width.reference must be > 0, got ", spec.reference_width));
  }
  if (!(spec.contact_spacing > 0.0) || spec.contact_spacing > internal::kMaxContactSpacing) {
    return absl::InvalidArgumentError(absl::StrCat(
        "gripper '", spec.name, "': sampling.contact_spacing must be in (0, 0.02] m, got ",
        spec.contact_spacing));
  }
  if (!(spec.contact_allowance >= 0.0) || spec.contact_allowance > internal::kMaxContactAllowance) {
    return absl::InvalidArgumentError(absl::StrCat(
        "gripper '", spec.name, "': collision.contact_allowance must be in [0, 0.01] m, got ",
        spec.contact_allowance));
  }
  return absl::OkStatus();
}

}  // namespace

namespace internal {

absl::StatusOr<PointCloud> SampleContactFaces(const FingerSpec& finger, GripKind grip,
                                              double spacing, uint64_t seed) {
  auto sampled = SampleMeshSurface(finger.contact, {.spacing = spacing, .seed = seed});
  if (!sampled.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("contact surface: ", sampled.status().message()));
  }
  if (sampled->size() < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("contact surface too small to sample: ", sampled->size(),
                     " samples at spacing ", spacing, " m, at least 3 are needed"));
  }
  // Contact normals must point toward the part: into the grasp (toward −side·y) for an
  // external grip, out of it for an internal one.
  const double toward_part = (grip == GripKind::kInternal ? 1.0 : -1.0) * finger.side *
                             sampled->normals.row(1).sum() / sampled->size();
  if (!(toward_part > 0.05)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "contact normals point away from the part (mean component toward it ", toward_part,
        grip == GripKind::kInternal ? ", an internal grip: out of the grasp" : ", into the grasp",
        "); flip the contact mesh's triangle winding"));
  }
  return sampled;
}

}  // namespace internal

absl::StatusOr<GripperModel> GripperModel::Create(GripperSpec spec,
                                                  const GripperModelOptions& options) {
  if (options.pyramid_levels < 1 || options.pyramid_levels > 8) {
    return absl::InvalidArgumentError(
        absl::StrCat("pyramid_levels must be in [1, 8], got ", options.pyramid_levels));
  }
  FITGRASP_RETURN_IF_ERROR(ValidateWidths(spec));
  if (spec.fingers[0].side != -1 || spec.fingers[1].side != 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "gripper '", spec.name, "': fingers must be ordered [negative side, positive side]"));
  }
  // Sample each finger's contact faces once, at the finest spacing.
  std::array<PointCloud, 2> dense;
  for (int f = 0; f < 2; ++f) {
    const FingerSpec& finger = spec.fingers[f];
    if (finger.body.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("gripper '", spec.name, "': finger '", finger.name, "' has no body mesh"));
    }
    auto sampled = internal::SampleContactFaces(finger, spec.grip, spec.contact_spacing,
                                                options.sampling_seed + f);
    if (!sampled.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "gripper '", spec.name, "': finger '", finger.name, "' ", sampled.status().message()));
    }
    dense[f] = *std::move(sampled);
  }
  GripperModel model;
  model.fingertip_extent_ = std::max(spec.fingers[0].body.vertices.row(2).maxCoeff(),
                                     spec.fingers[1].body.vertices.row(2).maxCoeff());
  model.spec_ = std::move(spec);
  for (int level = 0; level < options.pyramid_levels; ++level) {
    const double voxel = model.spec_.contact_spacing * std::pow(std::numbers::sqrt2, level);
    ContactSamples samples;
    std::array<PointCloud, 2> thinned;
    int total = 0;
    for (int f = 0; f < 2; ++f) {
      thinned[f] = level == 0 ? dense[f] : VoxelThin(dense[f], voxel);
      total += thinned[f].size();
    }
    samples.p_GP.resize(3, total);
    samples.n_G.resize(3, total);
    samples.side.resize(total);
    int k = 0;
    for (int f = 0; f < 2; ++f) {
      const int n = thinned[f].size();
      samples.p_GP.middleCols(k, n) = thinned[f].points;
      samples.n_G.middleCols(k, n) = thinned[f].normals;
      samples.side.segment(k, n).setConstant(model.spec_.fingers[f].side);
      k += n;
    }
    if (samples.count(-1) < 3 || samples.count(1) < 3) {
      if (level == 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("gripper '", model.spec_.name,
                         "': contact surfaces give fewer than 3 samples per "
                         "finger at spacing ",
                         model.spec_.contact_spacing, " m"));
      }
      break;  // Coarser levels would be too sparse: the pyramid stops here.
    }
    model.levels_.push_back(std::move(samples));
  }
  return model;
}

Eigen::Matrix3Xd GripperModel::ContactPointsAtWidth(int level, double width) const {
  const ContactSamples& s = levels_.at(level);
  Eigen::Matrix3Xd p = s.p_GP;
  p.row(1) += (0.5 * (width - spec_.reference_width)) * s.side.transpose();
  return p;
}

double GripperModel::ApproachWidth(double width, double clearance) const {
  const double released = width + release_sign() * 2.0 * clearance;
  return release_sign() > 0.0 ? std::min(spec_.max_width, std::max(width, released))
                              : std::max(spec_.min_width, std::min(width, released));
}

Eigen::Isometry3d GripperModel::FingerOffset(int index, double width) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation().y() = spec_.fingers.at(index).side * 0.5 * (width - spec_.reference_width);
  return X;
}

TriangleMesh GripperModel::BodyMeshAtWidth(double width) const {
  TriangleMesh mesh;
  for (int f = 0; f < 2; ++f) {
    AppendMesh(TransformMesh(spec_.fingers[f].body, FingerOffset(f, width)), &mesh);
  }
  for (const GripperBox& box : spec_.palm_boxes) AppendMesh(MeshOfBox(box), &mesh);
  for (const TriangleMesh& palm : spec_.palm_meshes) AppendMesh(palm, &mesh);
  for (const GripperCylinder& c : spec_.wrist_cylinders) AppendMesh(MeshOfCylinder(c), &mesh);
  return mesh;
}

TriangleMesh MeshOfBox(const GripperBox& box) {
  return TransformMesh(MakeBoxMesh(box.size), box.X_GB);
}

TriangleMesh MeshOfCylinder(const GripperCylinder& cylinder, int segments) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 2 * segments + 2);
  const double h = 0.5 * cylinder.length;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    const double x = cylinder.radius * std::cos(a);
    const double y = cylinder.radius * std::sin(a);
    mesh.vertices.col(i) = cylinder.X_GC * Eigen::Vector3d(x, y, -h);
    mesh.vertices.col(segments + i) = cylinder.X_GC * Eigen::Vector3d(x, y, h);
  }
  const int bottom = 2 * segments;
  const int top = bottom + 1;
  mesh.vertices.col(bottom) = cylinder.X_GC * Eigen::Vector3d(0, 0, -h);
  mesh.vertices.col(top) = cylinder.X_GC * Eigen::Vector3d(0, 0, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    mesh.triangles.push_back({i, j, segments + i});
    mesh.triangles.push_back({j, segments + j, segments + i});
    mesh.triangles.push_back({bottom, j, i});
    mesh.triangles.push_back({top, segments + i, segments + j});
  }
  return mesh;
}

}  // namespace fitgrasp
