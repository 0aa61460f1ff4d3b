#include "core/sim/bin_model.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

absl::Status CheckLength(const char* field, double value, double min, double max) {
  if (!std::isfinite(value) || value < min || value > max) {
    return absl::InvalidArgumentError(
        absl::StrCat("bin ", field, " = ", value, " m; expected ", min, " .. ", max, " m"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateBin(const BinDescription& bin) {
  for (const auto& check : {CheckLength("inner size x", bin.inner_size.x(), 0.02, 5.0),
                            CheckLength("inner size y", bin.inner_size.y(), 0.02, 5.0),
                            CheckLength("wall height", bin.wall_height, 0.005, 1.0),
                            CheckLength("wall thickness", bin.wall_thickness, 0.001, 0.2),
                            CheckLength("floor thickness", bin.floor_thickness, 0.001, 0.2)}) {
    if (!check.ok()) return check;
  }
  return absl::OkStatus();
}

TriangleMesh MakeBinMesh(const BinDescription& bin) {
  const double ix = 0.5 * bin.inner_size.x(), iy = 0.5 * bin.inner_size.y();
  const double ox = ix + bin.wall_thickness, oy = iy + bin.wall_thickness;
  const double h = bin.wall_height, f = -bin.floor_thickness;
  TriangleMesh mesh;
  // 0-3 outer bottom, 4-7 outer top, 8-11 inner top rim, 12-15 inner floor; each ring is
  // counter-clockwise seen from +z: (-x,-y), (+x,-y), (+x,+y), (-x,+y).
  const double xs[4] = {-1, 1, 1, -1}, ys[4] = {-1, -1, 1, 1};
  mesh.vertices.resize(3, 16);
  for (int i = 0; i < 4; ++i) {
    mesh.vertices.col(i) = Eigen::Vector3d(xs[i] * ox, ys[i] * oy, f);
    mesh.vertices.col(4 + i) = Eigen::Vector3d(xs[i] * ox, ys[i] * oy, h);
    mesh.vertices.col(8 + i) = Eigen::Vector3d(xs[i] * ix, ys[i] * iy, h);
    mesh.vertices.col(12 + i) = Eigen::Vector3d(xs[i] * ix, ys[i] * iy, 0.0);
  }
  auto quad = [&mesh](int a, int b, int c, int d) {
    mesh.triangles.emplace_back(a, b, c);
    mesh.triangles.emplace_back(a, c, d);
  };
  quad(0, 3, 2, 1);      // Outer bottom, facing -z.
  quad(12, 13, 14, 15);  // Inner floor, facing +z.
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    quad(i, j, 4 + j, 4 + i);            // Outer wall, facing out.
    quad(4 + i, 4 + j, 8 + j, 8 + i);    // Rim, facing +z.
    quad(8 + i, 8 + j, 12 + j, 12 + i);  // Inner wall, facing the cavity.
  }
  return mesh;
}

}  // namespace fitgrasp
