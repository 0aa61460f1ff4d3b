#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/geometry/point_cloud.h"
#include "core/geometry/triangle_mesh.h"
#include "core/sim/camera_rig.h"
#include "core/sim/cloud_fusion.h"
#include "core/sim/depth_image.h"
#include "core/sim/depth_sensor.h"
#include "core/sim/object_model.h"
#include "core/sim/object_placer.h"
#include "core/sim/scene_description.h"

namespace fitgrasp {

/// How full the bin is when `SceneOptions::num_objects` is not given.
enum class ClutterLevel {
  kLight,  ///< 3 to 6 parts.
  kHeavy,  ///< 20 to 26 parts.
};

/// Options for GenerateScene. One `seed` drives everything: the parts drawn, their drop and
/// settling, and each camera's noise (the `seed` fields of the nested options are ignored).
struct SceneOptions {
  uint64_t seed = 1;
  ClutterLevel clutter = ClutterLevel::kLight;
  /// Parts to drop (>= 1); unset = drawn from the seed within the clutter level's range.
  std::optional<int> num_objects;
  /// Library parts to draw from: these ids and every part of these categories; both empty = the
  /// whole library.
  std::vector<std::string> library_ids;
  std::vector<std::string> categories;
  bool use_library = true;               ///< false: draw only from `user_meshes`.
  std::vector<std::string> user_meshes;  ///< STL/OBJ/PLY files added to the pool.
  double user_mesh_scale = 1.0;          ///< Unit scale of the user meshes (0.001 for mm).
  BinDescription bin;                    ///< Bin size and pose (its `mesh` is set on output).
  CameraRigOptions cameras;
  DepthSensorOptions sensor;
  PlacementOptions placement;
  CloudFusionOptions fusion;  ///< Its crop_W is set from the bin when crop_cloud_to_bin.
  /// Render the floor the bin stands on (label -1) around the bin, as a real cell sees it.
  bool render_floor = true;
  /// Keep only cloud points within the bin's outer walls (up to 0.5 m above the rim), as a robot
  /// cell crops its cloud; the depth images keep everything.
  bool crop_cloud_to_bin = true;
  std::string generator = "fitgrasp-sim";  ///< Written to scene.json.
};

/// Checks the options that do not need files. Errors: kInvalidArgument naming the field.
absl::Status Validate(const SceneOptions& options);

/// Wall-clock seconds spent per stage.
struct SceneTimings {
  double load_s = 0.0;    ///< Building/loading the part meshes.
  double place_s = 0.0;   ///< Drop and settle.
  double render_s = 0.0;  ///< Both cameras: rendering and sensor model.
  double fusion_s = 0.0;  ///< Back-projection, normals, fusion.
  double total_s = 0.0;
};

/// A generated scene in memory, ready for WriteSceneFolder.
struct GeneratedScene {
  SceneDescription description;        ///< Ground truth; object meshes named "meshes/<name>.stl".
  std::vector<SimObjectModel> models;  ///< Distinct parts used.
  std::vector<int> object_model;       ///< Per description object: its index in `models`.
  TriangleMesh bin_mesh;               ///< Frame B.
  std::vector<DepthImage> depth;       ///< Per camera, after the sensor model.
  PointCloud cloud;                    ///< Fused, in the frame of camera_0, normals + labels.
  SceneTimings timings;
  int distance_queries = 0;  ///< FCL distance queries of the placement.
};

/// Called with one line of progress per stage (e.g. to print on stderr); may be empty.
using ProgressCallback = std::function<void(const std::string&)>;

/// Builds a bin scene: draws the parts, drops and settles them (DropAndSettle), renders both
/// cameras (SimulateDepthSensor) and fuses their clouds into camera_0's frame. Deterministic
/// for a given options value. Errors: kInvalidArgument for bad options, zero parts, an unknown id
/// or category, a part larger than the bin, a camera looking away; kNotFound for a missing user
/// mesh; each naming the offending value.
absl::StatusOr<GeneratedScene> GenerateScene(const SceneOptions& options,
                                             const ProgressCallback& progress = nullptr);

}  // namespace fitgrasp
