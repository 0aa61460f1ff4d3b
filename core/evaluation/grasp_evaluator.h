#pragma once

#include <array>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <Eigen/Geometry>

#include "core/evaluation/grasp_lines.h"
#include "core/evaluation/ground_truth_scene.h"
#include "core/gripper/gripper_model.h"

namespace fitgrasp {

/// Options of GraspEvaluator (docs/evaluation.md explains each check).
struct GraspEvaluationOptions {
  /// Coulomb friction coefficient μ between fingers and objects (>= 0).
  double friction_coefficient = 0.4;
  /// Edges of each linearised friction cone (3..64).
  int friction_cone_edges = 8;
  /// Ferrari–Canny margin above which a grasp counts as force closure (>= 0, normalised
  /// wrench units); the default only absorbs round-off.
  double min_epsilon = 1e-6;
  /// How far the gripper is swept back along −z_G from the grasp pose to check the approach
  /// (m, >= 0; 0 skips the approach and closing checks).
  double approach_distance = 0.10;
  /// The jaws approach this much wider than the planned width (m, >= 0, clamped to the
  /// gripper's max width) and then close: wrap-around fingertips such as the default gripper's
  /// grooves cannot slide onto a part at the final width. An internal grip approaches this much
  /// narrower (at least its min width) and opens.
  double approach_opening = 0.010;
  /// Largest motion of any gripper point between two checked poses of the approach and closing
  /// sweeps (m, > 0).
  double sweep_step = 0.002;
  /// A contact-face sample touches an object when its distance to the object's surface is at
  /// most this (m, > 0).
  double contact_tolerance = 0.001;
  /// Force closure uses the samples of each finger that would touch first when the jaw
  /// squeezes: within this band (m, >= 0) of that finger's closest sample (or of the surface,
  /// where the finger penetrates). It stands for the part seating itself and the pads' give
  /// under the grip: 0.1 mm lets a slightly tilted fit settle into line contact, while a rod in
  /// a wider groove still touches along a strip only (±10° of arc for 12 mm in 20 mm).
  double contact_band = 0.0001;
  /// Spacing of the samples on the fingers' contact faces (m, > 0): the resolution of the
  /// contact area.
  double contact_sample_spacing = 0.0005;
  /// A touching sample counts only if the object's outward normal is within this angle (rad,
  /// (0, π]) of the finger face's pushing direction (drops grazing samples past an edge).
  double max_normal_angle = std::numbers::pi / 3.0;
  /// Contacts per finger handed to the force-closure test, spread by farthest-point sampling
  /// (>= 1). qhull's cost grows steeply with the wrench count (2 · this · cone edges): 6 keeps
  /// ε within about 5 % of 12 contacts at a quarter of the time.
  int max_contacts_per_finger = 6;
};

/// Checks `options` (kInvalidArgument naming the field and value).
absl::Status Validate(const GraspEvaluationOptions& options);

/// Where in the motion a collision was found.
enum class CollisionPhase {
  kGrasp,     ///< At the grasp pose and planned width.
  kApproach,  ///< While sweeping back along −z_G at the open width.
  kClosing,   ///< While the jaws close from the open width to the planned width.
};

/// "collision", "approach_collision" or "closing_collision" (the reason prefix).
const char* CollisionPhaseName(CollisionPhase phase);

/// One gripper part intersecting one ground-truth solid.
struct CollisionHit {
  CollisionPhase phase = CollisionPhase::kGrasp;
  std::string part;       ///< Gripper part name, e.g. "finger:left", "palm:body".
  std::string part_kind;  ///< "finger", "palm" or "wrist".
  std::string obstacle;   ///< "object_<id>" or "bin".
  /// Approach: distance swept back along −z_G (m); closing: the jaw width (m); grasp: 0.
  double at = 0.0;
};

/// The verdict on one grasp and what was measured on the ground truth.
struct GraspVerdict {
  bool success = false;  ///< collision-free (incl. approach) ∧ both fingers on one object ∧ FC.
  bool width_in_range = true;
  bool collision_free = true;  ///< At the grasp pose.
  bool approach_free = true;   ///< Approach and closing sweeps (true when not checked).
  bool force_closure = false;
  int object_id = -1;      ///< SceneObject::id of `object`, -1 when none.
  int contact_points = 0;  ///< Contacts used in the force-closure test.
  /// "ok", or why not: width_out_of_range, collision:<kind>:<obstacle>,
  /// approach_collision:<kind>:<obstacle>, closing_collision:<kind>:<obstacle>, no_contact,
  /// one_finger_contact, different_objects, no_force_closure (docs/evaluation.md).
  std::string reason;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  ///< The grasp in the world.
  double width = 0.0;                                      ///< Planned jaw width, m.
  double approach_width = 0.0;  ///< Jaw opening the approach was checked at, m.
  /// Grasp-pose hits (all of them), then the first colliding pose of each sweep (all its hits).
  std::vector<CollisionHit> hits;
  /// Per finger (spec order): the object it touches most ("" = none) and its touching samples.
  std::array<std::string, 2> finger_object;
  std::array<int, 2> finger_samples = {0, 0};
  std::string object;  ///< The object both fingers touch ("" = none).
  /// Contact area per finger on `object`, m² (touching samples × area per sample).
  std::array<double, 2> contact_area = {0.0, 0.0};
  /// RMS distance of the touching samples of both fingers to `object`'s surface, m (NaN when
  /// no object is touched by both).
  double fit_error = std::numeric_limits<double>::quiet_NaN();
  /// How deep the contact faces sink into any object at the planned width, m (0 = nowhere;
  /// saturates at 5 mm). Above the gripper's contact_allowance the fit was too narrow.
  double penetration = 0.0;
  double epsilon = 0.0;  ///< Ferrari–Canny margin (0 when not force closure).
  double seconds = 0.0;  ///< Wall time of this evaluation.
};

/// Scores planned grasps against a scene's ground truth (GT meshes, not the noisy cloud):
/// (a) the whole gripper is free of every object and the bin at the planned width, the contact
/// faces allowed to sink up to the gripper's contact_allowance, and along the approach and the
/// jaw closing; (b) both fingers' contact faces touch the same object, with the contact area
/// and fit error measured on its mesh; (c) the contacts hold it in force closure with Coulomb
/// friction. Immutable after Create; Evaluate is const and thread-safe. Movable, not copyable.
class GraspEvaluator {
 public:
  /// Builds the gripper's collision model and dense contact-face samples. Errors:
  /// kInvalidArgument for bad options or gripper geometry.
  static absl::StatusOr<GraspEvaluator> Create(const GripperModel& gripper,
                                               const GraspEvaluationOptions& options = {});

  ~GraspEvaluator();
  GraspEvaluator(GraspEvaluator&&) noexcept;
  GraspEvaluator& operator=(GraspEvaluator&&) noexcept;
  GraspEvaluator(const GraspEvaluator&) = delete;
  GraspEvaluator& operator=(const GraspEvaluator&) = delete;

  /// The verdict on `grasp` (pose X_CG in the scene's cloud camera frame C; its
  /// pregrasp_width, if any, is the approach opening). Errors: kInvalidArgument for a
  /// non-finite pose or width; kInternal if qhull fails.
  absl::StatusOr<GraspVerdict> Evaluate(const GroundTruthScene& scene,
                                        const PlannedGrasp& grasp) const;

  /// The verdict on a grasp given directly in the world frame W. `pregrasp_width` (m) is the
  /// jaw opening during the approach; nullopt = width + options().approach_opening. Either is
  /// clamped to [width, the gripper's max width].
  absl::StatusOr<GraspVerdict> EvaluateInWorld(
      const GroundTruthScene& scene, const Eigen::Isometry3d& X_WG, double width,
      std::optional<double> pregrasp_width = std::nullopt) const;

  const GraspEvaluationOptions& options() const;

 private:
  class Impl;
  explicit GraspEvaluator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fitgrasp
