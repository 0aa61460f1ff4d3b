#include "core/planning/hidden_half.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "absl/strings/str_cat.h"
#include <Eigen/Dense>

#include "core/geometry/circle_fit.h"

namespace fitgrasp {
namespace {

// Gauss-Newton on the geometric distances |q - c| - r, from `c`.
Circle2d GeometricCircle(const std::vector<Eigen::Vector2d>& q, Circle2d c) {
  for (int iteration = 0; iteration < 10; ++iteration) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (const Eigen::Vector2d& p : q) {
      const Eigen::Vector2d d = p - c.centre;
      const double n = d.norm();
      if (n < 1e-12) continue;
      const Eigen::Vector3d J(-d.x() / n, -d.y() / n, -1.0);
      const double r = n - c.radius;
      JtJ += J * J.transpose();
      Jtr += J * r;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) break;
    c.centre += step.head<2>();
    c.radius += step(2);
    if (step.norm() < 1e-9) break;
  }
  return c;
}

double Rms(const std::vector<Eigen::Vector2d>& q, const Circle2d& c) {
  double sum = 0.0;
  for (const Eigen::Vector2d& p : q) sum += std::pow((p - c.centre).norm() - c.radius, 2);
  return q.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(q.size()));
}

}  // namespace

absl::Status Validate(const HiddenHalfOptions& o) {
  const auto bad = [](const char* field, auto value, const char* want) {
    return absl::InvalidArgumentError(
        absl::StrCat("hidden_half.", field, " must be ", want, ", got ", value));
  };
  if (o.min_points < 3) return bad("min_points", o.min_points, ">= 3");
  if (!(o.max_rms > 0.0)) return bad("max_rms", o.max_rms, "> 0 m");
  if (!(o.min_radius_to_width > 0.0)) {
    return bad("min_radius_to_width", o.min_radius_to_width, "> 0");
  }
  if (!(o.max_radius_to_width >= o.min_radius_to_width)) {
    return bad("max_radius_to_width", o.max_radius_to_width, ">= min_radius_to_width");
  }
  if (!(o.min_arc >= 0.0 && o.min_arc <= 2.0 * M_PI))
    return bad("min_arc", o.min_arc, "in [0, 2 pi]");
  if (!(o.max_centre_offset >= 0.0)) return bad("max_centre_offset", o.max_centre_offset, ">= 0");
  if (!(o.side_margin >= 0.0)) return bad("side_margin", o.side_margin, ">= 0 m");
  if (o.min_hits < 1) return bad("min_hits", o.min_hits, ">= 1");
  if (!(o.contact_allowance >= 0.0)) {
    return bad("contact_allowance", o.contact_allowance, ">= 0 m");
  }
  return absl::OkStatus();
}

std::optional<RoundSection> FitRoundSection(const Eigen::Matrix3Xd& points_G) {
  std::vector<Eigen::Vector2d> q;
  q.reserve(static_cast<size_t>(points_G.cols()));
  for (Eigen::Index i = 0; i < points_G.cols(); ++i) q.emplace_back(points_G(1, i), points_G(2, i));
  std::optional<Circle2d> c = FitCircleAlgebraic(q);
  if (!c) return std::nullopt;
  *c = GeometricCircle(q, *c);
  // Two rounds of trimming: points off the circle by more than 3 RMS (flying pixels, a
  // neighbour's edge) do not pull it.
  for (int round = 0; round < 2; ++round) {
    const double limit = 3.0 * Rms(q, *c);
    std::vector<Eigen::Vector2d> kept;
    kept.reserve(q.size());
    for (const Eigen::Vector2d& p : q) {
      if (std::abs((p - c->centre).norm() - c->radius) <= limit) kept.push_back(p);
    }
    if (kept.size() < 3 || kept.size() == q.size()) break;
    q = std::move(kept);
    *c = GeometricCircle(q, *c);
  }
  if (!std::isfinite(c->radius) || c->radius <= 0.0 || !c->centre.allFinite()) return std::nullopt;
  RoundSection section;
  section.centre_yz = c->centre;
  section.radius = c->radius;
  section.rms = Rms(q, *c);
  section.points = static_cast<int>(q.size());
  // The arc the points span, as angles about the centre from −z (up, toward the palm).
  double lo = M_PI;
  double hi = -M_PI;
  for (const Eigen::Vector2d& p : q) {
    const Eigen::Vector2d d = p - c->centre;
    const double a = std::atan2(d.x(), -d.y());
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  section.arc = std::max(0.0, hi - lo);
  return section;
}

FingerExtent FingerExtentOf(const GripperCollisionVolume& gripper) {
  FingerExtent extent;
  extent.tip_z = -std::numeric_limits<double>::infinity();
  for (const GripperCollisionVolume::Part& part : gripper.parts()) {
    if (part.finger < 0) continue;
    const AlignedBox& b = part.volume.bounds();
    extent.half_length = std::max({extent.half_length, std::abs(b.min.x()), std::abs(b.max.x())});
    extent.tip_z = std::max(extent.tip_z, b.max.z());
  }
  return extent;
}

std::optional<SectionBetweenFingers> FindSectionBetweenFingers(const PlanningScene& scene,
                                                               const FingerExtent& extent,
                                                               const Eigen::Isometry3d& X_CG,
                                                               double width,
                                                               const HiddenHalfOptions& options) {
  if (extent.half_length <= 0.0) return std::nullopt;
  const double half_width = 0.5 * width + options.side_margin;
  const SceneLevel& level = scene.pyramid().level(0);
  const Eigen::Isometry3d X_GC = X_CG.inverse();
  const double reach = std::sqrt(extent.half_length * extent.half_length + half_width * half_width +
                                 std::pow(std::max(extent.tip_z, width), 2));
  std::vector<Eigen::Vector3d> picked;
  for (const Neighbor& n : level.index.WithinRadius(X_CG.translation(), reach, false)) {
    if (scene.IsVirtualSurfacePoint(n.index)) continue;  // Side completion's walls are guesses.
    const Eigen::Vector3d p = X_GC * level.points.col(n.index);
    if (std::abs(p.x()) > extent.half_length || std::abs(p.y()) > half_width ||
        p.z() > extent.tip_z) {
      continue;
    }
    picked.push_back(p);
  }
  if (static_cast<int>(picked.size()) < options.min_points) return std::nullopt;
  SectionBetweenFingers out;
  out.points_G.resize(3, static_cast<Eigen::Index>(picked.size()));
  for (size_t k = 0; k < picked.size(); ++k) {
    out.points_G.col(static_cast<Eigen::Index>(k)) = picked[k];
  }
  const std::optional<RoundSection> section = FitRoundSection(out.points_G);
  if (!section || section->points < options.min_points || section->rms > options.max_rms ||
      section->radius < options.min_radius_to_width * width ||
      section->radius > options.max_radius_to_width * width || section->arc < options.min_arc ||
      std::abs(section->centre_yz.x()) > options.max_centre_offset * width) {
    return std::nullopt;
  }
  out.section = *section;
  return out;
}

CollisionVerdict CheckHiddenHalf(const GripperCollisionVolume& gripper, const PlanningScene& scene,
                                 const Eigen::Isometry3d& X_CG, double width,
                                 const HiddenHalfOptions& options) {
  if (!options.enabled || gripper.gripper().grip() == GripKind::kInternal) return {};
  const std::optional<SectionBetweenFingers> found =
      FindSectionBetweenFingers(scene, FingerExtentOf(gripper), X_CG, width, options);
  if (!found) return {};
  const Eigen::Matrix3Xd& points_G = found->points_G;
  // The points above the axis (toward the palm), mirrored below it; none under the floor.
  const double axis_z = found->section.centre_yz.y();
  const std::optional<PlaneFit>& floor = scene.support_plane();
  Eigen::Matrix3Xd mirrored(3, points_G.cols());
  Eigen::Index m = 0;
  for (Eigen::Index i = 0; i < points_G.cols(); ++i) {
    if (points_G(2, i) >= axis_z) continue;
    Eigen::Vector3d p = points_G.col(i);
    p.z() = 2.0 * axis_z - p.z();
    if (floor && floor->normal.dot(X_CG * p) + floor->offset < 0.0) continue;
    mirrored.col(m++) = p;
  }
  mirrored.conservativeResize(3, m);
  return CheckFingersAgainst(gripper, mirrored, width, options.contact_allowance, options.min_hits,
                             "hidden");
}

}  // namespace fitgrasp
