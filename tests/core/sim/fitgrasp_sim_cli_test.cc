// Runs the fitgrasp-sim binary (path from CMake) and checks its exit codes and messages.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace {

struct SimRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr.
};

SimRun Sim(const std::string& args) {
  const std::string command = std::string(FITGRASP_SIM_BINARY) + " " + args + " 2>&1";
  SimRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 512> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) run.output += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string OutDir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fitgrasp_sim_cli_" + name)).string();
}

TEST(FitgraspSimCliTest, ListsTheObjectLibrary) {
  const SimRun run = Sim("--list-objects");

  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.output.find("shaft_d20_l80"), std::string::npos);
  EXPECT_NE(run.output.find("categories"), std::string::npos);
}

TEST(FitgraspSimCliTest, WritesASceneFolder) {
  const std::string dir = OutDir("scene");

  const SimRun run = Sim("--objects 3 --seed 2 --resolution 320x240 --out " + dir);

  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file :
       {"scene.json", "cloud.pcd", "depth_0.png", "depth_1.png", "preview.png", "bin.stl"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  EXPECT_FALSE(std::filesystem::is_empty(dir + "/meshes"));
}

TEST(FitgraspSimCliTest, BadInputExitsWithStatusTwoAndAMessage) {
  const SimRun zero = Sim("--objects 0 --out " + OutDir("zero"));
  const SimRun mesh = Sim("--mesh /nonexistent/part.stl --out " + OutDir("mesh"));
  const SimRun bin = Sim("--ids shaft_d16_l110 --bin-size 0.07,0.05 --out " + OutDir("bin"));
  const SimRun away = Sim("--camera-target 0,0,3 --out " + OutDir("away"));

  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.output.find("number of objects = 0"), std::string::npos) << zero.output;
  EXPECT_EQ(mesh.exit_code, 2);
  EXPECT_NE(mesh.output.find("/nonexistent/part.stl"), std::string::npos) << mesh.output;
  EXPECT_EQ(bin.exit_code, 2);
  EXPECT_NE(bin.output.find("does not fit the bin"), std::string::npos) << bin.output;
  EXPECT_EQ(away.exit_code, 2);
  EXPECT_NE(away.output.find("looks away"), std::string::npos) << away.output;
}

}  // namespace
