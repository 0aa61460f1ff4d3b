#include "core/planning/explorer.h"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace fitgrasp {
namespace {

double Unit(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

Eigen::Isometry3d SampleSeedPose(const Eigen::Vector3d& anchor_C, const SeedPoseOptions& options,
                                 const std::array<uint64_t, 4>& bits,
                                 const std::optional<Eigen::Vector3d>& principal_axis_C) {
  const Eigen::Vector3d axis = options.approach_axis_C.normalized();
  // Uniform direction on the spherical cap of half-angle θ around `axis`.
  const double cos_max = std::cos(options.cone_half_angle);
  const double cos_t = 1.0 - Unit(bits[0]) * (1.0 - cos_max);
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const double phi = 2.0 * std::numbers::pi * Unit(bits[1]);
  const Eigen::Vector3d u =
      (std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
          .cross(axis)
          .normalized();
  const Eigen::Vector3d v = axis.cross(u);
  const Eigen::Vector3d z = cos_t * axis + sin_t * (std::cos(phi) * u + std::sin(phi) * v);
  // Roll about z: the jaw across the principal axis when there is one, else uniform.
  Eigen::Vector3d y;
  const Eigen::Vector3d across =
      principal_axis_C ? Eigen::Vector3d(z.cross(*principal_axis_C)) : Eigen::Vector3d::Zero();
  if (options.roll == SeedRoll::kPrincipalAxis && across.norm() > 0.3) {
    const double jitter = (2.0 * Unit(bits[2]) - 1.0) * options.roll_jitter;
    const double flip = Unit(bits[3]) < 0.5 ? 0.0 : std::numbers::pi;
    y = Eigen::AngleAxisd(jitter + flip, z) * across.normalized();
  } else {
    const Eigen::Vector3d helper =
        std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    y = Eigen::AngleAxisd(2.0 * std::numbers::pi * Unit(bits[2]), z) * z.cross(helper).normalized();
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = anchor_C + options.depth * z;
  return X;
}

namespace {

// Count, sum and sum of outer products of the offsets from `anchor` of `points` within `radius`.
struct Moments {
  int n = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
};

Moments NeighbourhoodMoments(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& anchor,
                             double radius, bool with_outer) {
  const double r2 = radius * radius;
  Moments m;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d d = points.col(i) - anchor;
    if (d.squaredNorm() > r2) continue;
    m.sum += d;
    if (with_outer) m.outer += d * d.transpose();
    ++m.n;
  }
  return m;
}

}  // namespace

Eigen::Vector3d CentreAcrossApproach(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& p,
                                     const Eigen::Vector3d& approach_C, double radius, int steps) {
  const Eigen::Vector3d a = approach_C.normalized();
  Eigen::Vector3d centre = p;
  for (int step = 0; step < steps; ++step) {
    const Moments m = NeighbourhoodMoments(points, centre, radius, /*with_outer=*/false);
    if (m.n < 10) break;
    const Eigen::Vector3d shift = m.sum / m.n;
    centre += shift - shift.dot(a) * a;
  }
  return centre;
}

std::optional<Eigen::Vector3d> PrincipalAxis(const Eigen::Matrix3Xd& points,
                                             const Eigen::Vector3d& anchor, double radius) {
  const Moments m = NeighbourhoodMoments(points, anchor, radius, /*with_outer=*/true);
  if (m.n < 10) return std::nullopt;
  const Eigen::Vector3d mean = m.sum / m.n;
  const Eigen::Matrix3d covariance = m.outer / m.n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  const Eigen::Vector3d values = eig.eigenvalues();  // Ascending.
  if (!(values[2] > 2.0 * values[1])) return std::nullopt;
  return Eigen::Vector3d(eig.eigenvectors().col(2));
}

}  // namespace fitgrasp
