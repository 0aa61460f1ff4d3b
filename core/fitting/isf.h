#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/fitting/correspondence_matcher.h"
#include "core/fitting/ipfo.h"
#include "core/fitting/scene_pyramid.h"
#include "core/gripper/gripper_model.h"

namespace fitgrasp {

/// Options of iterative surface fitting (the paper's Alg. 1; defaults from its Sec. IV-A).
struct IsfOptions {
  int levels = 4;            ///< L, pyramid levels (capped by the gripper's and scene's).
  int max_iterations = 200;  ///< I0; level l allows I0 / 2^l iterations.
  double tolerance = 0.008;  ///< ε0; level l stops when η ∈ [1 − 2^l ε0, 1 + 2^l ε0].
  /// Also stop a level when one iteration moves the finger samples by less than this RMS,
  /// metres (η is 0/0-unstable there).
  double min_step = 1e-6;
  CorrespondenceOptions correspondence = {};
  IpfoOptions ipfo = {};
};

/// kInvalidArgument naming the first bad field.
absl::Status Validate(const IsfOptions& options);

/// How an ISF run ended.
enum class IsfOutcome {
  kConverged,              ///< Every level met the η test (or the min_step test).
  kIterationLimit,         ///< Some level hit I_l; the fit is still returned.
  kTooFewCorrespondences,  ///< Matching lost the surface (fewer than min_pairs pairs).
  kFingerWithoutContact,   ///< One finger has no facing surface near it.
  kNotAntipodal,           ///< The fingers' patches do not face opposite ways.
};

/// Short name of an outcome ("converged", "iteration_limit", ...).
const char* IsfOutcomeName(IsfOutcome outcome);

/// Result of one ISF run. Frames: C is the scene cloud's frame, G the gripper frame.
struct IsfResult {
  IsfOutcome outcome = IsfOutcome::kConverged;
  std::string reason;  ///< Human-readable detail for failures and limits.
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();  ///< Fitted gripper pose.
  double width = 0.0;               ///< Fitted jaw width d, metres, within [d_min, d_max].
  bool width_at_limit = false;      ///< The width ended on d_min or d_max (clamped).
  double fit_error = 0.0;           ///< E / pairs at the final pose (point-to-plane + normal), m².
  double point_to_plane_rms = 0.0;  ///< RMS of (p̂ − q)·n_q over the final pairs, metres.
  double point_rms = 0.0;           ///< RMS of |p̂ − q| over the final pairs, metres.
  double normal_error = 0.0;        ///< Mean (1 + n̂·n_q) over the final pairs (0 = opposed).
  std::array<int, 2> correspondences = {0, 0};  ///< Final pairs on finger −y and +y.
  std::array<int, 2> touching = {0, 0};   ///< Level-0 samples touching the surface, per finger.
  double coverage = 0.0;                  ///< Touching samples / level-0 contact samples, 0..1.
  std::vector<int> iterations_per_level;  ///< [l] = iterations spent at level l.
  int total_iterations = 0;
  int ipfo_rounds = 0;  ///< Palm+finger rounds summed over all IPFO calls.
  bool ok() const {
    return outcome == IsfOutcome::kConverged || outcome == IsfOutcome::kIterationLimit;
  }
};

/// Fits the contact surfaces of `gripper` to `scene` from the start pose `X_CG_start` and width
/// `start_width` (clamped into range): for l = L−1 … 0, downsampled finger samples, then
/// repeat {nearest-neighbour matching, filtering, IPFO, update} until the displacement ratio η
/// settles. A failure to keep contact is an outcome, not an error. Thread-safe: reads `gripper`
/// and `scene` only. Errors: kInvalidArgument for bad options.
absl::StatusOr<IsfResult> RunIsf(const GripperModel& gripper, const ScenePyramid& scene,
                                 const Eigen::Isometry3d& X_CG_start, double start_width,
                                 const IsfOptions& options = {});

/// Level-0 correspondences of the gripper's contact samples at X_CG and `width` as they stand
/// (matching and filtering only, options.correspondence).
Correspondences Level0Pairs(const GripperModel& gripper, const ScenePyramid& scene,
                            const Eigen::Isometry3d& X_CG, double width,
                            const IsfOptions& options = {});

/// Scores the gripper at X_CG and `width` as they stand (no optimisation): level-0 matching and
/// the error, coverage and contact fields of an IsfResult (iteration fields stay 0). The outcome
/// is kConverged when the pose has usable pairs, else the matching failure.
IsfResult EvaluateFit(const GripperModel& gripper, const ScenePyramid& scene,
                      const Eigen::Isometry3d& X_CG, double width, const IsfOptions& options = {});

/// `fit` moved to X_CG and `width` and scored there (EvaluateFit), with fit's iteration counts
/// (the work that led there). Check ok(): the new pose may have no usable pairs.
IsfResult RescoreMovedFit(const GripperModel& gripper, const ScenePyramid& scene,
                          const IsfResult& fit, const Eigen::Isometry3d& X_CG, double width,
                          const IsfOptions& options = {});

}  // namespace fitgrasp
