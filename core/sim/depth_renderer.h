#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"
#include "core/sim/depth_image.h"
#include "core/sim/scene_description.h"

namespace fitgrasp {

/// One mesh to render: `mesh` (frame M, non-owning, must outlive the call) placed at X_WM.
struct RenderItem {
  const TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  int32_t label = -1;  ///< Written to DepthImage::label where this mesh is the nearest surface.
};

/// Options for RenderDepth.
struct DepthRenderOptions {
  /// Near clipping plane (camera z, metres, > 0): triangles are clipped against it.
  double near = 0.05;
};

/// Ideal depth image of `items` seen by the pinhole `camera` (its X_WC, fx, fy, cx, cy, size):
/// a z-buffer rasterizer that tests every pixel centre (u, v) against each projected triangle and
/// takes the exact depth of the triangle's plane along that pixel's ray, so planes and
/// polyhedra render without interpolation error. Both windings are drawn (open user meshes
/// render too). No noise: see SimulateDepthSensor.
DepthImage RenderDepth(const CameraDescription& camera, const std::vector<RenderItem>& items,
                       const DepthRenderOptions& options = {});

}  // namespace fitgrasp
