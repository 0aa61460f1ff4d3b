#pragma once

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "core/sim/depth_image.h"

namespace fitgrasp {

/// Writes the depth of `image` as a 16-bit single-channel PNG: value = round(depth /
/// depth_scale), 0 = no return; depths beyond 65535 units are written as 0. Errors:
/// kInvalidArgument for an empty image or depth_scale <= 0, kInternal when the file cannot be
/// written (naming it).
absl::Status SaveDepthPng(const std::string& path, const DepthImage& image, double depth_scale);

/// Reads a 16-bit depth PNG back (depth = value · depth_scale; labels -1, cos_incidence 0).
/// Errors: kNotFound (no file), kInvalidArgument (not a 16-bit single-channel image, bad scale).
absl::StatusOr<DepthImage> LoadDepthPng(const std::string& path, double depth_scale);

}  // namespace fitgrasp
