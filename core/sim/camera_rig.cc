#include "core/sim/camera_rig.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

// Pose of a camera at p_W looking at target_W, image +x as close to `right_W` as possible.
absl::StatusOr<Eigen::Isometry3d> LookAt(const Eigen::Vector3d& p_W,
                                         const Eigen::Vector3d& target_W,
                                         const Eigen::Vector3d& right_W) {
  const Eigen::Vector3d forward = target_W - p_W;
  if (forward.norm() < 1e-6) {
    return absl::InvalidArgumentError("camera position coincides with its target");
  }
  const Eigen::Vector3d z = forward.normalized();
  Eigen::Vector3d x = right_W - right_W.dot(z) * z;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z.y() * z;
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x;
  X_WC.linear().col(1) = y;
  X_WC.linear().col(2) = z;
  X_WC.translation() = p_W;
  return X_WC;
}

}  // namespace

absl::Status Validate(const CameraRigOptions& o) {
  if (o.width < 16 || o.width > 8192 || o.height < 16 || o.height > 8192) {
    return absl::InvalidArgumentError(absl::StrCat("camera image size ", o.width, "x", o.height,
                                                   " px; expected 16 .. 8192 each"));
  }
  if (!(o.focal_px > 0.0 && std::isfinite(o.focal_px))) {
    return absl::InvalidArgumentError(
        absl::StrCat("camera focal length ", o.focal_px, " px; expected > 0"));
  }
  if (!(o.height_above_floor > 0.0 && o.height_above_floor < 10.0)) {
    return absl::InvalidArgumentError(absl::StrCat("camera height above the floor ",
                                                   o.height_above_floor, " m; expected (0, 10)"));
  }
  if (!(o.spread >= 0.0 && o.spread < 10.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("camera spread ", o.spread, " m; expected [0, 10)"));
  }
  if (!o.target_B.allFinite()) {
    return absl::InvalidArgumentError("camera target is not finite");
  }
  if (!(o.depth_scale > 0.0 && o.depth_scale <= 0.01)) {
    return absl::InvalidArgumentError(
        absl::StrCat("camera depth_scale ", o.depth_scale, " m/unit; expected (0, 0.01]"));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<CameraDescription>> MakeCameraRig(const BinDescription& bin,
                                                             const CameraRigOptions& options) {
  if (absl::Status s = Validate(options); !s.ok()) return s;
  std::vector<CameraDescription> cameras;
  const Eigen::Vector3d target_W = bin.X_WB * options.target_B;
  const Eigen::Vector3d right_W = bin.X_WB.linear() * Eigen::Vector3d::UnitX();
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    const Eigen::Vector3d p_W =
        bin.X_WB * Eigen::Vector3d(0.0, side * options.spread, options.height_above_floor);
    absl::StatusOr<Eigen::Isometry3d> X_WC = LookAt(p_W, target_W, right_W);
    if (!X_WC.ok()) return X_WC.status();
    CameraDescription c;
    c.name = absl::StrCat("camera_", i);
    c.width = options.width;
    c.height = options.height;
    c.fx = c.fy = options.focal_px;
    c.cx = 0.5 * (options.width - 1);
    c.cy = 0.5 * (options.height - 1);
    c.X_WC = *X_WC;
    c.depth_png = absl::StrCat("depth_", i, ".png");
    c.depth_scale = options.depth_scale;
    if (absl::Status s = CheckCameraSeesBin(c, bin); !s.ok()) return s;
    cameras.push_back(c);
  }
  return cameras;
}

absl::Status CheckCameraSeesBin(const CameraDescription& camera, const BinDescription& bin) {
  const Eigen::Vector3d p_C = camera.X_WC.inverse() * bin.X_WB.translation();
  if (!(p_C.z() > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "camera '", camera.name, "' looks away from the bin: the bin centre is at z = ", p_C.z(),
        " m in the camera frame (behind the camera)"));
  }
  const double u = camera.fx * p_C.x() / p_C.z() + camera.cx;
  const double v = camera.fy * p_C.y() / p_C.z() + camera.cy;
  if (u < 0 || v < 0 || u > camera.width - 1 || v > camera.height - 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "camera '", camera.name, "' looks away from the bin: the bin centre projects to pixel (", u,
        ", ", v, "), outside its ", camera.width, "x", camera.height, " image"));
  }
  return absl::OkStatus();
}

}  // namespace fitgrasp
