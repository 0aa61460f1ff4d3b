#pragma once

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/evaluation/mesh_surface_query.h"
#include "core/sim/scene_description.h"

namespace fcl {
template <typename S>
class CollisionObject;
using CollisionObjectd = CollisionObject<double>;
}  // namespace fcl

namespace fitgrasp {

/// One solid of the ground truth a grasp can hit: a scene object or the bin.
struct SceneObstacle {
  std::string name;    ///< "object_<id>" (the id is the object's cloud label) or "bin".
  int object_id = -1;  ///< SceneObject::id, or -1 for the bin.
  bool is_bin = false;
  std::string mesh;  ///< Mesh path as scene.json names it (empty for a bin built from its size).
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  ///< The mesh's frame O in W.
  Eigen::Vector3d p_Wcom = Eigen::Vector3d::Zero();  ///< Centre of mass (uniform density), in W.
  double radius = 0.0;  ///< Largest distance from the centre of mass to a mesh vertex, m.
  Eigen::AlignedBox3d bounds_W = Eigen::AlignedBox3d();  ///< World AABB of the mesh.
};

/// A scene folder's ground truth ready for grasp evaluation: scene.json, every object mesh and
/// the bin (its mesh, or, when scene.json names none, the closed bin mesh of core/sim/bin_model.h
/// built from its size), each as an FCL object in the world W and as an exact surface query in its
/// own frame. Immutable after Load; every accessor is const and thread-safe. Movable, not copyable.
class GroundTruthScene {
 public:
  /// Loads `folder`/scene.json and the meshes it names (relative to `folder`). Errors:
  /// kNotFound (folder, scene.json or a mesh missing, naming it), kInvalidArgument (malformed
  /// scene.json, unreadable mesh, bad bin size, no camera named by cloud.frame), each naming the
  /// scene folder.
  static absl::StatusOr<GroundTruthScene> Load(const std::string& folder);

  /// Builds the scene from an already parsed description; mesh paths are relative to `folder`.
  static absl::StatusOr<GroundTruthScene> Create(SceneDescription description,
                                                 const std::string& folder);

  ~GroundTruthScene();
  GroundTruthScene(GroundTruthScene&&) noexcept;
  GroundTruthScene& operator=(GroundTruthScene&&) noexcept;
  GroundTruthScene(const GroundTruthScene&) = delete;
  GroundTruthScene& operator=(const GroundTruthScene&) = delete;

  const std::string& folder() const;
  const SceneDescription& description() const;
  /// The camera whose frame C the fused cloud (and so every planned grasp) is expressed in.
  const CameraDescription& cloud_camera() const;
  /// Pose of the cloud camera C in W: X_WG = X_WC · X_CG.
  const Eigen::Isometry3d& X_WC() const { return cloud_camera().X_WC; }

  /// Obstacles: the objects in scene.json order, then the bin (if the scene has one).
  int num_obstacles() const;
  const SceneObstacle& obstacle(int i) const;
  /// The obstacle as an FCL object posed in W (AABB current).
  const fcl::CollisionObjectd& collision_object(int i) const;
  /// Closest-point queries against the obstacle's mesh, in its frame O (see obstacle(i).X_WO).
  const MeshSurfaceQuery& surface(int i) const;

 private:
  class Impl;
  explicit GroundTruthScene(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fitgrasp
