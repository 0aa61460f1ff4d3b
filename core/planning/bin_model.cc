#include "core/planning/bin_model.h"

#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"

namespace fitgrasp {

absl::Status Validate(const BinModel& bin) {
  const double values[] = {bin.inner_size.x(), bin.inner_size.y(), bin.wall_height,
                           bin.wall_thickness, bin.floor_thickness};
  const char* names[] = {"bin.inner_size.x", "bin.inner_size.y", "bin.wall_height",
                         "bin.wall_thickness", "bin.floor_thickness"};
  for (int i = 0; i < 5; ++i) {
    if (!(values[i] > 0.0) || values[i] > 5.0) {
      return absl::InvalidArgumentError(
          absl::StrCat(names[i], " must be in (0, 5] m, got ", values[i]));
    }
  }
  if (!bin.X_CB.matrix().allFinite()) return absl::InvalidArgumentError("bin pose is not finite");
  return absl::OkStatus();
}

Eigen::Matrix3Xd SampleBinSurfaces(const BinModel& bin, double spacing) {
  std::vector<Eigen::Vector3d> pts;
  const double hx = 0.5 * bin.inner_size.x(), hy = 0.5 * bin.inner_size.y();
  const double t = bin.wall_thickness, h = bin.wall_height, f = bin.floor_thickness;
  // A face: origin o, edge vectors u and v; points on a regular grid.
  auto face = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const int nu = std::max(1, static_cast<int>(std::ceil(u.norm() / spacing)));
    const int nv = std::max(1, static_cast<int>(std::ceil(v.norm() / spacing)));
    for (int i = 0; i <= nu; ++i) {
      for (int j = 0; j <= nv; ++j) pts.push_back(o + u * (1.0 * i / nu) + v * (1.0 * j / nv));
    }
  };
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  face({-hx, -hy, 0}, 2 * hx * X, 2 * hy * Y);                       // Inner floor.
  face({-hx - t, -hy - t, -f}, 2 * (hx + t) * X, 2 * (hy + t) * Y);  // Underside.
  for (const double s : {-1.0, 1.0}) {
    face({s * hx, -hy, 0}, 2 * hy * Y, h * Z);                         // Inner walls (x = ±hx).
    face({-hx, s * hy, 0}, 2 * hx * X, h * Z);                         // Inner walls (y = ±hy).
    face({s * (hx + t), -hy - t, -f}, 2 * (hy + t) * Y, (h + f) * Z);  // Outer walls.
    face({-hx - t, s * (hy + t), -f}, 2 * (hx + t) * X, (h + f) * Z);
    face({s * hx, -hy - t, h}, s * t * X, 2 * (hy + t) * Y);  // Rims.
    face({-hx, s * hy, h}, 2 * hx * X, s * t * Y);
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = bin.X_CB * pts[i];
  return out;
}

}  // namespace fitgrasp
