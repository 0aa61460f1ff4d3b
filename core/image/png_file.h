#pragma once

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <opencv2/core/mat.hpp>

namespace fitgrasp {

/// How ReadPng hands back the pixels.
enum class PngPixels {
  kAsStored,  ///< Gray 8/16-bit, BGR or BGRA 8/16-bit as in the file (palettes become BGR).
  kBgr8,      ///< Always 8-bit BGR (16-bit samples scaled down, alpha dropped, gray repeated).
};

/// Writes `image` as a PNG at `path`: CV_8UC1, CV_16UC1 (a 16-bit depth image, values kept
/// exactly), CV_8UC3 (BGR) or CV_8UC4 (BGRA), fast zlib compression. Errors:
/// kInvalidArgument for an empty image or another type (naming it), kInternal when the file
/// cannot be written (naming the path and libpng's or the system's reason).
///
/// Through libpng rather than OpenCV's imgcodecs: Debian's imgcodecs links GDAL and with it
/// about 110 more shared libraries, which every process that wrote a PNG loaded at start
/// (0.10 s of a 0.27 s `fitgrasp plan --list-options`).
absl::Status WritePng(const std::string& path, const cv::Mat& image);

/// Reads the PNG at `path`. Errors: kNotFound for a missing file, kInvalidArgument for one that
/// is not a PNG or is damaged (naming the path and libpng's reason).
absl::StatusOr<cv::Mat> ReadPng(const std::string& path, PngPixels pixels = PngPixels::kAsStored);

}  // namespace fitgrasp
