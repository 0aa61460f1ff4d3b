#pragma once

// Small scene folders for evaluation tests, written the way fitgrasp-sim writes them
// (scene.json, meshes/*.stl, bin.stl, depth_0.png) so the evaluator is tested without the
// simulator. World W: z up, the bin's inner floor centred at the origin, inner 0.30 x 0.20 m,
// walls 0.12 m high and 0.01 m thick. camera_0 (the cloud frame) looks straight down from 0.7 m.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"
#include "core/gripper/gripper_model.h"
#include "core/sim/scene_description.h"

namespace fitgrasp::testing {

/// One object of a synthetic scene: its mesh in O and its pose in W.
struct SyntheticObject {
  std::string name;
  TriangleMesh mesh_O;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
};

/// A fresh, empty folder under the test temp dir named after `name` and the running test.
std::filesystem::path FreshTempDir(const std::string& name);

/// The description WriteSyntheticScene writes (objects get ids 1, 2, ... in order).
SceneDescription SyntheticDescription(const std::vector<SyntheticObject>& objects,
                                      bool bin_mesh = true);

/// Writes a scene folder at `folder` with `objects`, a bin (as bin.stl when `bin_mesh`, else
/// described by its size only) and a flat floor depth image for camera_0. Aborts on I/O errors.
void WriteSyntheticScene(const std::filesystem::path& folder,
                         const std::vector<SyntheticObject>& objects, bool bin_mesh = true);

/// An axis-aligned box of `size` centred at `centre` in W.
SyntheticObject BoxObject(const std::string& name, const Eigen::Vector3d& size,
                          const Eigen::Vector3d& centre);

/// A cylinder of `radius` and `length` along world x centred at `centre` (96 sides).
SyntheticObject CylinderObject(const std::string& name, double radius, double length,
                               const Eigen::Vector3d& centre);

/// A grasp pose X_WG at p_WG approaching straight down: x_G = x_W, y_G = −y_W, z_G = −z_W.
Eigen::Isometry3d TopDownGrasp(const Eigen::Vector3d& p_WG);

/// TopDownGrasp turned by `angle` (rad) about x_W: the retreat direction −z_G is
/// (0, sin angle, cos angle), i.e. tilted toward +y for a positive angle.
Eigen::Isometry3d TiltedGrasp(const Eigen::Vector3d& p_WG, double angle);

/// A fixed grooved gripper for tests that depend on the fingertip shape (the default gripper in
/// grippers/default may be redesigned): two 20 mm-long pads with symmetric 10 mm-radius grooves
/// 3 mm deep (arc ±45.57° about +y, groove bottoms 20 mm apart at the reference width 0.020),
/// fingers from z = −45 mm to the tips at z = +10 mm, 9 mm thick; the default's palm box
/// (50 x 70 x 30 mm at z = −60 mm) and wrist cylinder (r 25 mm, 40 mm long at z = −95 mm);
/// width 10–30 mm; contact allowance 1 mm.
const GripperModel& SymmetricGroovedGripper();

/// The grasp as the JSON line `fitgrasp plan --json` prints (pose in camera_0's frame C).
std::string GraspLine(const SceneDescription& scene, const Eigen::Isometry3d& X_WG, double width);

}  // namespace fitgrasp::testing
