#pragma once

#include "absl/status/status.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// A box bin for collision checks, in the request's cloud frame C: frame B has its origin at the
/// inner floor centre and +z_B pointing up out of the bin (toward the camera). Metres.
struct BinModel {
  Eigen::Vector2d inner_size = {0.30, 0.20};  ///< Inner floor, x_B by y_B.
  double wall_height = 0.12;
  double wall_thickness = 0.01;
  double floor_thickness = 0.01;
  Eigen::Isometry3d X_CB = Eigen::Isometry3d::Identity();
};

/// kInvalidArgument naming the bad field (sizes must be positive and below 5 m).
absl::Status Validate(const BinModel& bin);

/// Points on every face of the bin (inside and outside of the walls, rim, floor), spaced about
/// `spacing` metres, in C: obstacles for the collision test.
Eigen::Matrix3Xd SampleBinSurfaces(const BinModel& bin, double spacing);

}  // namespace fitgrasp
