#include "core/evaluation/evaluation_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;

SceneEvaluation OneFailedGrasp() {
  SceneEvaluation e;
  e.scene = "bin_7";
  PlannedGrasp g;
  g.line = 3;
  g.score = 0.5;
  e.grasps.push_back(g);
  GraspVerdict v;
  v.reason = "collision:palm:object_2";
  v.width = 0.02;
  v.collision_free = false;
  v.hits.push_back({CollisionPhase::kGrasp, "palm:body", "palm", "object_2", 0.0});
  e.verdicts.push_back(v);
  return e;
}

TEST(EvaluationReportTest, VerdictLineIsJsonWithTheMeasuredFields) {
  const SceneEvaluation e = OneFailedGrasp();

  const nlohmann::json j = nlohmann::json::parse(VerdictJsonLine(e, 0));

  EXPECT_EQ(j["scene"], "bin_7");
  EXPECT_EQ(j["line"], 3);
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["reason"], "collision:palm:object_2");
  EXPECT_TRUE(j["fit_error"].is_null());  // NaN: no object touched by both fingers.
  EXPECT_EQ(j["hits"][0]["part"], "palm:body");
  EXPECT_EQ(j["planned"]["score"], 0.5);
}

TEST(EvaluationReportTest, SummaryLineRoundTripsTheFigures) {
  const EvaluationSummary s = Summarize({OneFailedGrasp()});

  const nlohmann::json j = nlohmann::json::parse(SummaryJsonLine(s));

  EXPECT_EQ(j["summary"]["grasps"], 1);
  EXPECT_EQ(j["summary"]["collision_rate"], 1.0);
  EXPECT_EQ(j["summary"]["failures"]["collision"], 1);
}

TEST(EvaluationReportTest, TablesNameTheReasonAndRates) {
  const SceneEvaluation e = OneFailedGrasp();

  const std::string rows = VerdictTable(e);
  const std::string summary = SummaryTable(Summarize({e}));

  EXPECT_THAT(rows, HasSubstr("collision:palm:object_2"));
  EXPECT_THAT(summary, HasSubstr("success rate"));
  EXPECT_THAT(summary, HasSubstr("0.0 % (0/1)"));
}

}  // namespace
}  // namespace fitgrasp
