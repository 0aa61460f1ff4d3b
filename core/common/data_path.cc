#include "core/common/data_path.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace fitgrasp {

std::string DataPath(const std::string& relative) {
  std::vector<std::filesystem::path> roots;
  if (const char* env = std::getenv("FITGRASP_DATA_DIR"); env != nullptr && *env != '\0') {
    roots.emplace_back(env);
  }
  roots.emplace_back(FITGRASP_SOURCE_ROOT);
  roots.emplace_back("/usr/share/fitgrasp");
  std::error_code ec;
  for (const auto& root : roots) {
    const std::filesystem::path candidate = root / relative;
    if (std::filesystem::exists(candidate, ec)) return candidate.string();
  }
  return (std::filesystem::path(FITGRASP_SOURCE_ROOT) / relative).string();
}

}  // namespace fitgrasp
