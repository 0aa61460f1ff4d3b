#include "core/planning/pad_alignment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "absl/strings/str_cat.h"
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/planning/surface_under_pads.h"

namespace fitgrasp {
namespace {

constexpr double kFlatPadCosine = 0.99984769515639127;  // cos 1°

// Mean contact normal (toward the part) of finger `side` in G.
Eigen::Vector3d MeanPadNormal(const ContactSamples& samples, double side) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int s = 0; s < samples.size(); ++s) {
    if (samples.side(s) == side) sum += samples.n_G.col(s);
  }
  return sum.normalized();
}

// The least-squares plane of a finger's face: its centroid and its normal out of the part.
struct Face {
  Eigen::Vector3d centre;
  Eigen::Vector3d normal;
};

std::optional<Face> FitFace(const SceneLevel& surface, std::vector<int> indices,
                            const Eigen::Vector3d& pad_normal_C,
                            const PadAlignmentOptions& options) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  if (static_cast<int>(indices.size()) < options.min_points) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : indices) mean += surface.points.col(i);
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = surface.points.col(i) - mean;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(indices.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);  // Ascending.
  if (!(eig.eigenvalues()(1) >= options.min_spread * options.min_spread)) return std::nullopt;
  if (options.max_face_rms > 0.0 &&
      !(eig.eigenvalues()(0) <= options.max_face_rms * options.max_face_rms)) {
    return std::nullopt;
  }
  Eigen::Vector3d normal = eig.eigenvectors().col(0);
  if (normal.dot(pad_normal_C) > 0.0) normal = -normal;  // The face looks at the pad.
  return Face{mean, normal};
}

}  // namespace

absl::Status Validate(const PadAlignmentOptions& o) {
  if (!(o.lateral_radius > 0.0) || !(o.max_depth > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("pad alignment lateral_radius and max_depth must be > 0 m, got ",
                     o.lateral_radius, " and ", o.max_depth));
  }
  if (!(o.max_normal_angle > 0.0 && o.max_normal_angle <= std::numbers::pi / 2.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pad alignment max_normal_angle must be in (0, pi/2] rad, got ", o.max_normal_angle));
  }
  if (o.min_points < 3 || !(o.min_spread >= 0.0) || !(o.max_face_rms >= 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pad alignment min_points must be >= 3, min_spread and max_face_rms >= 0, got ",
        o.min_points, ", ", o.min_spread, " and ", o.max_face_rms));
  }
  if (!(o.max_turn >= 0.0 && o.max_turn <= std::numbers::pi / 2.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("align_pads_max_turn must be in [0, pi/2] rad, got ", o.max_turn));
  }
  return absl::OkStatus();
}

bool HasFlatPads(const GripperModel& gripper) {
  const ContactSamples& samples = gripper.contact_samples(0);
  for (const double side : {-1.0, 1.0}) {
    const Eigen::Vector3d mean = MeanPadNormal(samples, side);
    if (!mean.allFinite()) return false;
    for (int s = 0; s < samples.size(); ++s) {
      if (samples.side(s) == side && samples.n_G.col(s).dot(mean) < kFlatPadCosine) return false;
    }
  }
  return true;
}

absl::StatusOr<IsfResult> AlignPadsToFaces(const GripperModel& gripper, const ScenePyramid& scene,
                                           const IsfResult& fit, const IsfOptions& isf_options,
                                           const PadAlignmentOptions& options) {
  if (absl::Status valid = Validate(options); !valid.ok()) return valid;
  if (!HasFlatPads(gripper)) {
    return absl::InvalidArgumentError(absl::StrCat("align_pads needs flat pads, and gripper '",
                                                   gripper.name(), "' has curved contact faces"));
  }
  const SceneLevel& surface = scene.level(0);
  const ContactSamples& samples = gripper.contact_samples(0);
  std::array<std::vector<int>, 2> under;  // Surface points under finger −1 and +1.
  ForEachPointUnderSamples(gripper, surface, fit, options.lateral_radius, options.max_depth,
                           options.max_normal_angle, [&](int s, int point, double along) {
                             if (std::abs(along) <= options.max_depth) {
                               under[samples.side(s) < 0 ? 0 : 1].push_back(point);
                             }
                           });
  std::array<Eigen::Vector3d, 2> pad_normal_C;
  std::array<std::optional<Face>, 2> face;
  for (int f = 0; f < 2; ++f) {
    pad_normal_C[f] = fit.X_CG.linear() * MeanPadNormal(samples, f == 0 ? -1.0 : 1.0);
    face[f] = FitFace(surface, std::move(under[f]), pad_normal_C[f], options);
  }
  if (!face[0] && !face[1]) return fit;

  // Where finger +1's pad normal should point: against its face, and along finger −1's face
  // normal (the two pads are parallel); the bisector of both when both faces were found.
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  if (face[1]) target -= face[1]->normal;
  if (face[0]) target += face[0]->normal;
  if (!(target.norm() > 1e-9)) return fit;
  target.normalize();
  const double turn = std::acos(std::clamp(target.dot(pad_normal_C[1]), -1.0, 1.0));
  if (turn > options.max_turn) return fit;

  const bool both = face[0] && face[1];
  const Eigen::Vector3d pivot =
      both ? Eigen::Vector3d(0.5 * (face[0]->centre + face[1]->centre)) : fit.X_CG.translation();
  Eigen::Isometry3d rotate = Eigen::Isometry3d::Identity();
  rotate.linear() = Eigen::Quaterniond::FromTwoVectors(pad_normal_C[1], target).toRotationMatrix();
  rotate.translation() = pivot - rotate.linear() * pivot;
  Eigen::Isometry3d X_CG = rotate * fit.X_CG;
  double width = fit.width;
  if (both) {
    // The pads onto the planes: the planes' distance along the turned jaw, centred between them.
    const Eigen::Vector3d y_C = X_CG.linear().col(1);
    const double between = (face[1]->centre - face[0]->centre).dot(y_C);
    if (between > 0.0) {
      width = between;
      X_CG.translation() += y_C.dot(pivot - X_CG.translation()) * y_C;
    }
  }
  return MovedFitOrKept(gripper, scene, fit, X_CG, width, isf_options);
}

}  // namespace fitgrasp
