#pragma once

#include <string>

namespace fitgrasp {

/// Absolute path of a bundled data file (e.g. "grippers/default/gripper.yaml"): the first folder
/// holding it among $FITGRASP_DATA_DIR, the source tree this binary was built from, and
/// /usr/share/fitgrasp. Returns the source-tree path when none has it (errors then name it).
std::string DataPath(const std::string& relative);

}  // namespace fitgrasp
