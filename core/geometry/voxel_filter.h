#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace fitgrasp {

/// Indices (ascending) of one representative per occupied cubic voxel of edge `voxel` metres: the
/// point nearest the voxel's centre (as PCL's UniformSampling). Keeps real points, so thinned
/// points stay on the surface and keep their normals. `voxel` <= 0 keeps every point.
std::vector<int> VoxelThinIndices(const Eigen::Matrix3Xd& points, double voxel);

/// The cloud thinned by VoxelThinIndices (normals and labels follow their points).
PointCloud VoxelThin(const PointCloud& cloud, double voxel);

}  // namespace fitgrasp
