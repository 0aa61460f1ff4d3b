#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"

#include "core/sim/depth_image.h"

namespace fitgrasp {

/// Writes the depth images side by side as one colour PNG for people, as in the paper's Fig. 7
/// (d): depth in the jet colormap, red = near and blue = far, from the 2nd percentile of the
/// part pixels (labels >= 0; all pixels when there are no labels) to the 98th percentile of all
/// returns, so the parts spread over the colours; no return = black; each image captioned with its
/// entry of `titles` (may be empty). Errors: kInvalidArgument for no image or an image without
/// any return, kInternal when the file cannot be written.
absl::Status SaveDepthPreview(const std::string& path, const std::vector<DepthImage>& images,
                              const std::vector<std::string>& titles = {});

}  // namespace fitgrasp
