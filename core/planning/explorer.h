#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/planning/planning_scene.h"

namespace fitgrasp {

/// Where one ISF run starts.
struct Seed {
  int index = -1;   ///< Position in the request's sequence of seeds.
  int region = -1;  ///< The explorer's region (arm) it came from.
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();
  double width = 0.0;
};

/// How a seed's roll about its approach axis is chosen.
enum class SeedRoll {
  kRandom,         ///< Uniform, as in the paper.
  kPrincipalAxis,  ///< Jaw axis across the anchor neighbourhood's longest direction, ± jitter.
};

/// How seeds are oriented and placed around a region's anchor point.
struct SeedPoseOptions {
  /// Approach axis in the cloud frame: the bin's "down" (a camera looking into the bin: +z).
  Eigen::Vector3d approach_axis_C = Eigen::Vector3d::UnitZ();
  double cone_half_angle = 0.5235987755982988;  ///< rad (30°): approach sampled inside this cone.
  /// The start origin is pushed this far along the approach, metres, when the scene has no
  /// support plane. With one (the bin floor), a seed on a point h above the floor starts at
  /// max(h/2, fingertip_extent + floor_clearance) above it: a round part's axis, or just high
  /// enough for the fingertips to clear the floor beside a flat part.
  double depth = 0.010;
  /// With a support plane the depth is at most this, metres: a tall part's graspable features
  /// (rims, handles, ribs) are at most a jaw width thick, so half of the largest jaw width
  /// (15 mm for the default gripper) is as deep as a seed has to reach.
  double max_floor_depth = 0.015;
  double floor_clearance = 0.0015;  ///< Metres.
  SeedRoll roll = SeedRoll::kPrincipalAxis;
  double roll_jitter = 0.3490658503988659;  ///< rad (20°), uniform ± around the principal roll.
  double neighbourhood_radius = 0.015;      ///< Metres, for the principal axis.
  /// Past the paper: mean-shift steps that move a start point sideways (across the approach
  /// axis) to the centroid of the seed region within neighbourhood_radius, so the jaws start
  /// around a small part's middle rather than astride its edge (0 = start at the point).
  int centre_steps = 0;
};

/// A start pose at `anchor_C`: approach z_G uniform in the cone around the approach axis, origin
/// `depth` beyond the anchor along z_G (so the fingers straddle the surface). Roll: uniform, or,
/// with kPrincipalAxis and a `principal_axis_C`, the jaw axis y_G ⟂ that axis (± roll_jitter).
/// `bits` are four independent uniform 64-bit random numbers.
Eigen::Isometry3d SampleSeedPose(const Eigen::Vector3d& anchor_C, const SeedPoseOptions& options,
                                 const std::array<uint64_t, 4>& bits,
                                 const std::optional<Eigen::Vector3d>& principal_axis_C);

/// The longest direction (unit) of `points` within `radius` of `anchor`, or nullopt when the
/// neighbourhood is too small or not elongated (largest/second eigenvalue below 2).
std::optional<Eigen::Vector3d> PrincipalAxis(const Eigen::Matrix3Xd& points,
                                             const Eigen::Vector3d& anchor, double radius);

/// `p` moved `steps` times across `approach_C` to the centroid of `points` within `radius` of it
/// (a lateral mean shift); unchanged where fewer than 10 points are that close.
Eigen::Vector3d CentreAcrossApproach(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& p,
                                     const Eigen::Vector3d& approach_C, double radius, int steps);

/// Proposes ISF starts and learns from their outcomes within one request. The seam where the
/// learned (R-CNN) explorer plugs in beside the baseline k-means explorer. Not thread-safe: the
/// planner calls it from one thread, in seed order, so results are reproducible.
class Explorer {
 public:
  virtual ~Explorer() = default;
  virtual std::string name() const = 0;
  /// Called once per request, before any Propose: the prepared scene, the gripper's start width
  /// (d0) and fingertip extent (GripperModel::fingertip_extent), and the request's seed.
  virtual absl::Status Start(const PlanningScene& scene, double start_width,
                             double fingertip_extent, uint64_t seed) = 0;
  /// Up to `n` next seeds (fewer, or none, when the explorer is exhausted).
  virtual std::vector<Seed> Propose(int n) = 0;
  /// Outcome of a proposed seed: regret in [0, 1] (0 = ideal grasp, 1 = ISF lost the surface).
  virtual void Report(const Seed& seed, double regret) = 0;
  /// Number of regions (arms) the explorer works with.
  virtual int num_regions() const = 0;
};

}  // namespace fitgrasp
