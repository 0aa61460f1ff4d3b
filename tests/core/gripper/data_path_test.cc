// DataPath (core/common) finds bundled data such as grippers/default/gripper.yaml; tested here
// with the gripper files it exists for.
#include "core/common/data_path.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/core/geometry/scoped_temp_dir.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::ScopedTempDir;

// Sets FITGRASP_DATA_DIR for the scope of a test and restores it after.
class ScopedDataDir {
 public:
  explicit ScopedDataDir(const std::string& value) {
    if (const char* old = std::getenv("FITGRASP_DATA_DIR")) old_ = old;
    setenv("FITGRASP_DATA_DIR", value.c_str(), 1);
  }
  ~ScopedDataDir() {
    if (old_.empty()) {
      unsetenv("FITGRASP_DATA_DIR");
    } else {
      setenv("FITGRASP_DATA_DIR", old_.c_str(), 1);
    }
  }
  ScopedDataDir(const ScopedDataDir&) = delete;
  ScopedDataDir& operator=(const ScopedDataDir&) = delete;

 private:
  std::string old_;
};

TEST(DataPathTest, FindsBundledFilesInTheSourceTree) {
  const ScopedDataDir unset("");

  const std::string path = DataPath("grippers/default/gripper.yaml");

  EXPECT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_EQ(std::filesystem::path(path),
            std::filesystem::path(FITGRASP_SOURCE_ROOT) / "grippers/default/gripper.yaml");
}

TEST(DataPathTest, DataDirOverridesTheSourceTree) {
  const ScopedTempDir dir;
  std::filesystem::create_directories(dir.path() / "grippers/default");
  std::ofstream(dir.File("grippers/default/gripper.yaml")) << "format_version: 1\n";
  const ScopedDataDir data_dir(dir.path().string());

  const std::string path = DataPath("grippers/default/gripper.yaml");

  EXPECT_EQ(path, dir.File("grippers/default/gripper.yaml"));
}

TEST(DataPathTest, DataDirWithoutTheFileFallsBackToTheSourceTree) {
  const ScopedTempDir dir;
  const ScopedDataDir data_dir(dir.path().string());

  const std::string path = DataPath("grippers/default/gripper.yaml");

  EXPECT_EQ(std::filesystem::path(path),
            std::filesystem::path(FITGRASP_SOURCE_ROOT) / "grippers/default/gripper.yaml");
}

TEST(DataPathTest, MissingFileNamesItsSourceTreePath) {
  const ScopedDataDir unset("");

  const std::string path = DataPath("grippers/no_such_gripper/gripper.yaml");

  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(std::filesystem::path(path),
            std::filesystem::path(FITGRASP_SOURCE_ROOT) / "grippers/no_such_gripper/gripper.yaml");
}

}  // namespace
}  // namespace fitgrasp
