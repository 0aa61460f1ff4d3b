#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fitgrasp {

/// A box bin standing on the world floor: inner floor centred at the origin of its frame B,
/// walls up along +z. Metres.
struct BinDescription {
  Eigen::Vector2d inner_size = {0.30, 0.20};  ///< Inner floor, x by y.
  double wall_height = 0.12;                  ///< Above the inner floor.
  double wall_thickness = 0.01;
  double floor_thickness = 0.01;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::string mesh;  ///< Closed bin mesh (frame B), relative to the scene folder; may be empty.
};

/// One object in the scene.
struct SceneObject {
  int id = 0;              ///< Label of its points in the cloud (labels: -1 = bin/background).
  std::string name;        ///< e.g. "shaft_d20_l80".
  std::string category;    ///< e.g. "shaft".
  std::string library_id;  ///< Object-library key, or empty for a user mesh.
  std::string mesh;        ///< Mesh in the object frame O, metres, relative to the scene folder.
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
};

/// A pinhole depth camera. Frame C: +z viewing axis, +x right, +y down in the image.
struct CameraDescription {
  std::string name;  ///< "camera_0", "camera_1".
  int width = 640;
  int height = 480;
  double fx = 570.0, fy = 570.0, cx = 319.5, cy = 239.5;  ///< Pixels.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  std::string depth_png;      ///< 16-bit depth image, relative to the scene folder.
  double depth_scale = 1e-4;  ///< Metres per depth-PNG unit (0 = no return).
};

/// Everything `fitgrasp-sim` writes as ground truth (scene.json) and `fitgrasp-eval` reads.
/// World W: z up, origin at the bin's inner floor centre (unless X_WB says otherwise).
/// The fused cloud is expressed in the frame of camera `cloud_frame` (camera 0 by default):
/// the planner's "camera frame C", with +z looking down into the bin.
struct SceneDescription {
  int version = 1;
  uint64_t seed = 0;
  std::string generator;  ///< Program and version that wrote it.
  BinDescription bin;
  std::vector<SceneObject> objects;
  std::vector<CameraDescription> cameras;
  std::string cloud;  ///< Fused cloud file (PCD), relative to the folder.
  std::string cloud_frame = "camera_0";
  int cloud_points = 0;

  /// The camera named `cloud_frame`, or nullptr.
  const CameraDescription* CloudCamera() const;
};

/// Writes `scene` as JSON (format "fitgrasp-scene", version 1) to `path`.
absl::Status SaveSceneDescription(const SceneDescription& scene, const std::string& path);

/// Reads a scene.json. Errors: kNotFound (file), kInvalidArgument naming the bad field.
absl::StatusOr<SceneDescription> LoadSceneDescription(const std::string& path);

}  // namespace fitgrasp
