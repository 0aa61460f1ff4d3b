#pragma once

// A fresh, empty folder for one test's files, removed with its contents when the test ends.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>

#include "absl/strings/str_cat.h"
#include <gtest/gtest.h>

namespace fitgrasp::testing {

/// A folder under ::testing::TempDir() named after the running test and this process (so that
/// two builds running the same test at once do not collide). Not copyable.
class ScopedTempDir {
 public:
  ScopedTempDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = absl::StrCat("fitgrasp_", info == nullptr ? "test" : info->test_suite_name(),
                                    "_", info == nullptr ? "" : info->name(), "_", getpid());
    std::replace(name.begin(), name.end(), '/', '_');
    path_ = std::filesystem::path(::testing::TempDir()) / name;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    std::filesystem::create_directories(path_, ec);
  }
  ~ScopedTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// The path of `file` inside the folder, as a string.
  std::string File(const std::string& file) const { return (path_ / file).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace fitgrasp::testing
