#pragma once

#include <cstdint>

#include "absl/status/statusor.h"

#include "core/geometry/point_cloud.h"
#include "core/geometry/triangle_mesh.h"

namespace fitgrasp {

/// Options for SampleMeshSurface.
struct MeshSamplingOptions {
  /// Target spacing between neighbouring samples, metres (> 0). The result has about one point
  /// per `spacing^2` of surface area.
  double spacing = 0.001;
  /// Random candidates drawn per final sample before thinning (>= 1); more gives evener spacing.
  int oversampling = 6;
  /// Seed of the candidate draw: identical inputs and seed give identical samples.
  uint64_t seed = 1;
};

/// Samples points evenly over the surface of `mesh` with the outward face normal of the triangle
/// each point lies on: area-weighted random candidates thinned on a `spacing` voxel grid (the
/// candidate nearest each cell centre is kept). Errors: kInvalidArgument for an empty mesh, zero
/// area or bad options.
absl::StatusOr<PointCloud> SampleMeshSurface(const TriangleMesh& mesh,
                                             const MeshSamplingOptions& options = {});

}  // namespace fitgrasp
