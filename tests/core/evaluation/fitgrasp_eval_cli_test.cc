// Runs the fitgrasp-eval binary on synthetic scene folders and checks output and exit codes.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/core/evaluation/synthetic_scene.h"

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together.
};

CliRun Eval(const std::string& args) {
  const std::string command = std::string(FITGRASP_EVAL_BINARY) + " " + args + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe != nullptr && std::fgets(buffer, sizeof(buffer), pipe) != nullptr) run.out += buffer;
  const int status = pipe != nullptr ? pclose(pipe) : -1;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// A scene with a 20 mm shaft and a grasp file: one good grasp, one driven into the bin floor.
std::filesystem::path ShaftScene(const std::string& name) {
  std::filesystem::path folder = testing::FreshTempDir(name);
  const std::vector<testing::SyntheticObject> objects = {
      testing::CylinderObject("shaft", 0.01, 0.08, {0.0, 0.0, 0.04})};
  testing::WriteSyntheticScene(folder, objects);
  const SceneDescription d = testing::SyntheticDescription(objects);
  std::ofstream(folder / "grasps.jsonl")
      << testing::GraspLine(d, testing::TopDownGrasp({0.0, 0.0, 0.04}), 0.02) << "\n"
      << testing::GraspLine(d, testing::TopDownGrasp({0.0, 0.0, -0.02}), 0.02) << "\n"
      << R"({"summary": {"grasps": 2}})"
      << "\n";
  return folder;
}

TEST(FitgraspEvalCliTest, PrintsVerdictLinesAndASummary) {
  const auto scene = ShaftScene("a");

  const CliRun run = Eval("--scene " + scene.string() + " --json");

  ASSERT_EQ(run.exit_code, 0) << run.out;
  std::istringstream lines(run.out);
  std::string first, second, summary;
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, summary);
  EXPECT_EQ(nlohmann::json::parse(first)["reason"], "ok");
  EXPECT_THAT(std::string(nlohmann::json::parse(second)["reason"]), HasSubstr("collision:"));
  EXPECT_EQ(nlohmann::json::parse(summary)["summary"]["success_rate"], 0.5);
}

TEST(FitgraspEvalCliTest, AggregatesSeveralScenesAndWritesOverlays) {
  const auto a = ShaftScene("a");
  const auto b = ShaftScene("b");
  const std::string overlay = (a.parent_path() / "overlay.png").string();

  const CliRun run =
      Eval("--scene " + a.string() + " --scene " + b.string() + " --overlay " + overlay);

  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_THAT(run.out, HasSubstr("50.0 % (2/4)"));
  EXPECT_TRUE(std::filesystem::exists(a.parent_path() / "overlay_a.png"));
  EXPECT_TRUE(std::filesystem::exists(a.parent_path() / "overlay_b.png"));
}

// A tool set's grasp lines name their grippers: each is judged with its own. The good grasp of
// ShaftScene, 20 mm across the shaft, holds with the default grooves; as a bore gripper's (an
// internal grip) the same pose pushes its blades' backs onto the shaft.
TEST(FitgraspEvalCliTest, JudgesEachGraspWithTheGripperItNames) {
  const auto scene = ShaftScene("a");
  std::ifstream in(scene / "grasps.jsonl");
  std::string good;
  std::getline(in, good);
  nlohmann::json as_bore = nlohmann::json::parse(good);
  as_bore["gripper"] = "bore";
  nlohmann::json as_unknown = as_bore;
  as_unknown["gripper"] = "no_such_tool";
  std::ofstream(scene / "set.jsonl") << good << "\n" << as_bore.dump() << "\n";
  std::ofstream(scene / "unknown.jsonl") << good << "\n" << as_unknown.dump() << "\n";

  const CliRun run =
      Eval("--scene " + scene.string() + " --grasps " + (scene / "set.jsonl").string() + " --json");
  const CliRun drawn =
      Eval("--scene " + scene.string() + " --grasps " + (scene / "set.jsonl").string() +
           " --overlay " + (scene / "set.png").string());
  const CliRun unknown =
      Eval("--scene " + scene.string() + " --grasps " + (scene / "unknown.jsonl").string());

  ASSERT_EQ(run.exit_code, 0) << run.out;
  std::istringstream lines(run.out);
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_EQ(nlohmann::json::parse(first)["gripper"], "default");  // Names none: --gripper's.
  EXPECT_EQ(nlohmann::json::parse(first)["reason"], "ok");
  EXPECT_EQ(nlohmann::json::parse(second)["gripper"], "bore");
  EXPECT_EQ(nlohmann::json::parse(second)["success"], false);
  EXPECT_EQ(drawn.exit_code, 0) << drawn.out;
  EXPECT_TRUE(std::filesystem::exists(scene / "set.png"));
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.out, HasSubstr("unknown.jsonl:2: the grasp names gripper 'no_such_tool'"));
}

TEST(FitgraspEvalCliTest, BadInputExitsWithTwoAndNamesIt) {
  const auto scene = ShaftScene("a");
  std::ofstream(scene / "bad.jsonl") << "{\"position\": [0, 0, 0.5]}\n{oops\n";

  const CliRun missing = Eval("--scene /nonexistent/scene");
  const CliRun malformed =
      Eval("--scene " + scene.string() + " --grasps " + (scene / "bad.jsonl").string());
  const CliRun gripper = Eval("--scene " + scene.string() + " --gripper no_such_gripper");

  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.out, HasSubstr("/nonexistent/scene"));
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_THAT(malformed.out, HasSubstr("bad.jsonl:1: field 'quaternion_wxyz' is missing"));
  EXPECT_EQ(gripper.exit_code, 2);
  EXPECT_THAT(gripper.out, HasSubstr("unknown gripper 'no_such_gripper'"));
}

}  // namespace
}  // namespace fitgrasp
