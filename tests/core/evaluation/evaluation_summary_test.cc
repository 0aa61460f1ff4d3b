#include "core/evaluation/evaluation_summary.h"

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

constexpr double kTolerance = 1e-12;

GraspVerdict Verdict(const std::string& reason, double area = 0.0, double fit = 0.0) {
  GraspVerdict v;
  v.success = reason == "ok";
  v.reason = reason;
  v.collision_free = reason.rfind("collision:", 0) != 0;
  v.approach_free = reason.rfind("approach_collision:", 0) != 0;
  if (area > 0.0) {
    v.object = "object_1";
    v.contact_area = {area, area};
    v.fit_error = fit;
  }
  v.epsilon = v.success ? 0.2 : 0.0;
  return v;
}

SceneEvaluation Scene(const std::vector<GraspVerdict>& verdicts) {
  SceneEvaluation e;
  e.scene = "s";
  e.verdicts = verdicts;
  for (size_t i = 0; i < verdicts.size(); ++i) {
    PlannedGrasp g;
    g.line = static_cast<int>(i) + 1;
    g.rank = static_cast<int>(verdicts.size() - i);  // The last line is the best ranked.
    e.grasps.push_back(g);
  }
  return e;
}

TEST(EvaluationSummaryTest, AggregatesRatesOverScenes) {
  const std::vector<SceneEvaluation> scenes = {
      Scene({Verdict("ok", 2e-4, 1e-4), Verdict("collision:palm:object_2")}),
      Scene({Verdict("approach_collision:wrist:bin"), Verdict("no_force_closure", 4e-4, 3e-4),
             Verdict("ok", 2e-4, 1e-4)})};

  const EvaluationSummary s = Summarize(scenes);

  EXPECT_EQ(s.scenes, 2);
  EXPECT_EQ(s.grasps, 5);
  EXPECT_NEAR(s.success_rate, 0.4, kTolerance);
  EXPECT_NEAR(s.collision_rate, 0.4, kTolerance);
  EXPECT_NEAR(s.grasps_per_scene, 2.5, kTolerance);
  EXPECT_EQ(s.top1_successes, 1);  // Scene 1's best rank is the collision, scene 2's an ok.
  EXPECT_NEAR(s.mean_contact_area, 8e-4 / 3.0, kTolerance);
  EXPECT_NEAR(s.mean_fit_error, 5e-4 / 3.0, kTolerance);
  EXPECT_EQ(s.failures.at("collision"), 1);
  EXPECT_EQ(s.failures.at("approach_collision"), 1);
}

TEST(EvaluationSummaryTest, EmptyInputGivesZeros) {
  const EvaluationSummary s = Summarize({});

  EXPECT_EQ(s.grasps, 0);
  EXPECT_EQ(s.success_rate, 0.0);
  EXPECT_EQ(s.top1_scenes, 0);
}

}  // namespace
}  // namespace fitgrasp
