#pragma once

#include <string>

#include "absl/status/status.h"

#include "core/sim/scene_generator.h"

namespace fitgrasp {

/// Writes `scene` as a self-contained scene folder `dir` (created if missing):
///   scene.json   ground truth (SaveSceneDescription): bin, objects with poses X_WO, cameras
///   cloud.pcd    fused cloud in camera_0's frame: x y z, normals, label (object id, -1 = bin)
///   depth_0.png, depth_1.png   16-bit depth per camera (metres = value · depth_scale)
///   preview.png  both depth images in the jet colormap, side by side
///   bin.stl, meshes/<name>.stl  the bin (frame B) and each part (frame O), metres
/// Errors: kInternal naming the file that could not be written.
absl::Status WriteSceneFolder(const GeneratedScene& scene, const std::string& dir);

}  // namespace fitgrasp
