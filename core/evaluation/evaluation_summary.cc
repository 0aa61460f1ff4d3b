#include "core/evaluation/evaluation_summary.h"

#include <algorithm>
#include <limits>

#include "core/common/status_macros.h"

namespace fitgrasp {
namespace {

double Ratio(double numerator, int denominator) {
  return denominator > 0 ? numerator / denominator : 0.0;
}

// The index of the best-ranked grasp (lowest rank; grasps without a rank come after, in order).
int TopGrasp(const SceneEvaluation& e) {
  int best = 0;
  for (size_t i = 1; i < e.grasps.size(); ++i) {
    const int rank_i = e.grasps[i].rank.value_or(std::numeric_limits<int>::max());
    const int rank_best = e.grasps[best].rank.value_or(std::numeric_limits<int>::max());
    if (rank_i < rank_best) best = static_cast<int>(i);
  }
  return best;
}

}  // namespace

EvaluationSummary Summarize(const std::vector<SceneEvaluation>& evaluations) {
  EvaluationSummary s;
  double area = 0.0;
  double fit = 0.0;
  double epsilon = 0.0;
  double seconds = 0.0;
  for (const SceneEvaluation& e : evaluations) {
    FITGRASP_DEMAND(e.grasps.size() == e.verdicts.size());
    ++s.scenes;
    for (const GraspVerdict& v : e.verdicts) {
      ++s.grasps;
      seconds += v.seconds;
      if (v.success) {
        ++s.successes;
        epsilon += v.epsilon;
      } else {
        ++s.failures[v.reason.substr(0, v.reason.find(':'))];
      }
      if (!v.collision_free) {
        ++s.collisions;
      } else if (!v.approach_free) {
        ++s.approach_collisions;
      }
      if (!v.object.empty()) {
        ++s.contact_grasps;
        area += 0.5 * (v.contact_area[0] + v.contact_area[1]);
        fit += v.fit_error;
      }
    }
    if (!e.verdicts.empty()) {
      ++s.top1_scenes;
      if (e.verdicts[TopGrasp(e)].success) ++s.top1_successes;
    }
  }
  s.success_rate = Ratio(s.successes, s.grasps);
  s.collision_rate = Ratio(s.collisions + s.approach_collisions, s.grasps);
  s.grasps_per_scene = Ratio(s.grasps, s.scenes);
  s.top1_success_rate = Ratio(s.top1_successes, s.top1_scenes);
  s.mean_contact_area = Ratio(area, s.contact_grasps);
  s.mean_fit_error = Ratio(fit, s.contact_grasps);
  s.mean_epsilon = Ratio(epsilon, s.successes);
  s.mean_seconds = Ratio(seconds, s.grasps);
  return s;
}

}  // namespace fitgrasp
