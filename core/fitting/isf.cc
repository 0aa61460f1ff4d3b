#include "core/fitting/isf.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

#include "core/common/status_macros.h"

namespace fitgrasp {
namespace {

// Finger samples of `level` at `width`, posed by X_CG: positions and normals in C.
void PoseSamples(const GripperModel& gripper, int level, const Eigen::Isometry3d& X_CG,
                 double width, Eigen::Matrix3Xd* p_C, Eigen::Matrix3Xd* n_C) {
  *p_C =
      (X_CG.linear() * gripper.ContactPointsAtWidth(level, width)).colwise() + X_CG.translation();
  *n_C = X_CG.linear() * gripper.contact_samples(level).n_G;
}

IsfOutcome OutcomeOf(MatchStatus status) {
  switch (status) {
    case MatchStatus::kTooFewPairs:
      return IsfOutcome::kTooFewCorrespondences;
    case MatchStatus::kFingerWithoutContact:
      return IsfOutcome::kFingerWithoutContact;
    case MatchStatus::kNotAntipodal:
      return IsfOutcome::kNotAntipodal;
    case MatchStatus::kOk:
      break;
  }
  return IsfOutcome::kConverged;
}

// Fills the pose, width, contact and error fields of `result` from level-0 pairs at that pose;
// sets a failure outcome when the pairs are not usable.
void ScoreFit(const GripperModel& gripper, const Correspondences& pairs,
              const Eigen::Isometry3d& X_CG, double width, const IsfOptions& options,
              IsfResult* result) {
  result->X_CG = X_CG;
  result->width = width;
  const double span = gripper.max_width() - gripper.min_width();
  result->width_at_limit = width <= gripper.min_width() + 1e-9 * span + 1e-12 ||
                           width >= gripper.max_width() - 1e-9 * span - 1e-12;
  result->correspondences = pairs.per_finger;
  result->touching = pairs.touching;
  result->coverage = static_cast<double>(pairs.touching[0] + pairs.touching[1]) /
                     gripper.contact_samples(0).size();
  if (pairs.status != MatchStatus::kOk) {
    result->outcome = OutcomeOf(pairs.status);
    result->reason = absl::StrCat("final pose: ", IsfOutcomeName(result->outcome));
    return;
  }
  double e_plane = 0.0;
  const double e = FittingError(pairs, options.ipfo.alpha, &e_plane);
  const double n = pairs.size();
  result->fit_error = e / n;
  result->point_to_plane_rms = std::sqrt(e_plane / n);
  result->point_rms = std::sqrt((pairs.p - pairs.q).squaredNorm() / n);
  result->normal_error = (1.0 + (pairs.n_f.cwiseProduct(pairs.n_q)).colwise().sum().array()).mean();
}

}  // namespace

Correspondences Level0Pairs(const GripperModel& gripper, const ScenePyramid& scene,
                            const Eigen::Isometry3d& X_CG, double width,
                            const IsfOptions& options) {
  Eigen::Matrix3Xd p_C, n_C;
  PoseSamples(gripper, 0, X_CG, width, &p_C, &n_C);
  return MatchCorrespondences(p_C, n_C, gripper.contact_samples(0).side, scene.level(0),
                              options.correspondence);
}

IsfResult EvaluateFit(const GripperModel& gripper, const ScenePyramid& scene,
                      const Eigen::Isometry3d& X_CG, double width, const IsfOptions& options) {
  const Correspondences pairs = Level0Pairs(gripper, scene, X_CG, width, options);
  IsfResult result;
  ScoreFit(gripper, pairs, X_CG, width, options, &result);
  return result;
}

absl::Status Validate(const IsfOptions& o) {
  if (o.levels < 1 || o.levels > 8) {
    return absl::InvalidArgumentError(absl::StrCat("isf.levels must be in [1, 8], got ", o.levels));
  }
  if (o.max_iterations < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("isf.max_iterations must be >= 1, got ", o.max_iterations));
  }
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("isf.tolerance must be in (0, 1), got ", o.tolerance));
  }
  if (!(o.min_step >= 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat("isf.min_step must be >= 0, got ", o.min_step));
  }
  if (o.correspondence.min_pairs < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("isf.min_pairs must be >= 3, got ", o.correspondence.min_pairs));
  }
  if (!(o.ipfo.alpha >= 0.0) || o.ipfo.max_rounds < 1 || !(o.ipfo.damping >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("ipfo options out of range: alpha=", o.ipfo.alpha,
                     " max_rounds=", o.ipfo.max_rounds, " damping=", o.ipfo.damping));
  }
  return absl::OkStatus();
}

const char* IsfOutcomeName(IsfOutcome outcome) {
  switch (outcome) {
    case IsfOutcome::kConverged:
      return "converged";
    case IsfOutcome::kIterationLimit:
      return "iteration_limit";
    case IsfOutcome::kTooFewCorrespondences:
      return "too_few_correspondences";
    case IsfOutcome::kFingerWithoutContact:
      return "finger_without_contact";
    case IsfOutcome::kNotAntipodal:
      return "not_antipodal";
  }
  return "unknown";
}

absl::StatusOr<IsfResult> RunIsf(const GripperModel& gripper, const ScenePyramid& scene,
                                 const Eigen::Isometry3d& X_CG_start, double start_width,
                                 const IsfOptions& options) {
  FITGRASP_RETURN_IF_ERROR(Validate(options));
  if (!X_CG_start.matrix().allFinite() || !std::isfinite(start_width)) {
    return absl::InvalidArgumentError("ISF start pose or width is not finite");
  }
  const int levels = std::min({options.levels, gripper.num_levels(), scene.num_levels()});
  IsfResult result;
  result.iterations_per_level.assign(static_cast<size_t>(levels), 0);
  Eigen::Isometry3d X_CG = X_CG_start;
  double width = std::clamp(start_width, gripper.min_width(), gripper.max_width());
  Eigen::Matrix3Xd p_C, n_C, p0_C;
  bool hit_limit = false;

  // At level 0 the match after each update is computed at once: it feeds the next iteration or,
  // when the level stops, scores the final pose, so the final pose costs no extra matching.
  Correspondences pairs;
  bool have_pairs = false;
  for (int l = levels - 1; l >= 0; --l) {
    const SceneLevel& scene_level = scene.level(l);
    const Eigen::VectorXd& side = gripper.contact_samples(l).side;
    const int max_iterations = std::max(1, options.max_iterations >> l);  // I_l = I0 / 2^l
    const double epsilon = std::ldexp(options.tolerance, l);              // ε_l = 2^l ε0
    PoseSamples(gripper, l, X_CG, width, &p_C, &n_C);
    p0_C = p_C;
    have_pairs = false;
    const double rms_scale =
        1.0 / std::sqrt(static_cast<double>(std::max<Eigen::Index>(1, p_C.cols())));
    double e_s = std::numeric_limits<double>::infinity();
    double eta = 0.0;
    int it = 0;
    while ((eta < 1.0 - epsilon || eta > 1.0 + epsilon) && it < max_iterations) {
      ++it;
      const double e_sp = e_s;
      if (!have_pairs)
        pairs = MatchCorrespondences(p_C, n_C, side, scene_level, options.correspondence);
      have_pairs = false;
      if (pairs.status != MatchStatus::kOk) {
        result.iterations_per_level[static_cast<size_t>(l)] = it;
        result.total_iterations += it;
        result.outcome = OutcomeOf(pairs.status);
        result.reason = absl::StrFormat("level %d iteration %d: %s (%d + %d pairs)", l, it,
                                        IsfOutcomeName(result.outcome), pairs.per_finger[0],
                                        pairs.per_finger[1]);
        result.X_CG = X_CG;
        result.width = width;
        return result;
      }
      const IpfoResult step = SolveIpfo(pairs, X_CG.linear().col(1), width, gripper.min_width(),
                                        gripper.max_width(), options.ipfo);
      result.ipfo_rounds += step.rounds;
      X_CG = step.delta_X * X_CG;
      width = std::clamp(width + step.delta_width, gripper.min_width(), gripper.max_width());
      const Eigen::Matrix3Xd previous = p_C;
      PoseSamples(gripper, l, X_CG, width, &p_C, &n_C);
      e_s = (p_C - p0_C).norm();
      const double moved = (p_C - previous).norm() * rms_scale;
      eta = std::isinf(e_sp) ? 0.0 : (e_sp > 0.0 ? e_s / e_sp : 1.0);
      if (l == 0) {
        pairs = MatchCorrespondences(p_C, n_C, side, scene_level, options.correspondence);
        have_pairs = true;
      }
      if (moved < options.min_step) break;
    }
    result.iterations_per_level[static_cast<size_t>(l)] = it;
    result.total_iterations += it;
    if (it >= max_iterations && (eta < 1.0 - epsilon || eta > 1.0 + epsilon)) hit_limit = true;
  }

  // Score the final pose on level-0 correspondences matched at that pose.
  if (!have_pairs) {
    PoseSamples(gripper, 0, X_CG, width, &p_C, &n_C);
    pairs = MatchCorrespondences(p_C, n_C, gripper.contact_samples(0).side, scene.level(0),
                                 options.correspondence);
  }
  ScoreFit(gripper, pairs, X_CG, width, options, &result);
  if (result.outcome != IsfOutcome::kConverged) return result;
  if (hit_limit) {
    result.outcome = IsfOutcome::kIterationLimit;
    result.reason = "a pyramid level reached its iteration limit before η settled";
  }
  if (result.width_at_limit) {
    result.reason += result.reason.empty() ? "" : "; ";
    result.reason += absl::StrFormat("width clamped at %.4f m", width);
  }
  return result;
}

IsfResult RescoreMovedFit(const GripperModel& gripper, const ScenePyramid& scene,
                          const IsfResult& fit, const Eigen::Isometry3d& X_CG, double width,
                          const IsfOptions& options) {
  IsfResult moved = EvaluateFit(gripper, scene, X_CG, width, options);
  moved.iterations_per_level = fit.iterations_per_level;
  moved.total_iterations = fit.total_iterations;
  moved.ipfo_rounds = fit.ipfo_rounds;
  return moved;
}

}  // namespace fitgrasp
