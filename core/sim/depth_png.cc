#include "core/sim/depth_png.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include <opencv2/core.hpp>

#include "core/image/png_file.h"

namespace fitgrasp {

absl::Status SaveDepthPng(const std::string& path, const DepthImage& image, double depth_scale) {
  if (image.width <= 0 || image.height <= 0 ||
      image.depth.size() != static_cast<size_t>(image.width) * image.height) {
    return absl::InvalidArgumentError(absl::StrCat("depth image for '", path, "' is empty or ",
                                                   "inconsistent (", image.width, "x", image.height,
                                                   ")"));
  }
  if (!(depth_scale > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat("depth_scale = ", depth_scale, "; must be > 0"));
  }
  cv::Mat png(image.height, image.width, CV_16UC1);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const double units = std::round(image.depth_at(u, v) / depth_scale);
      png.at<uint16_t>(v, u) = units >= 1.0 && units <= 65535.0 ? static_cast<uint16_t>(units) : 0;
    }
  }
  return WritePng(path, png);
}

absl::StatusOr<DepthImage> LoadDepthPng(const std::string& path, double depth_scale) {
  if (!(depth_scale > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat("depth_scale = ", depth_scale, "; must be > 0"));
  }
  absl::StatusOr<cv::Mat> read = ReadPng(path);  // kNotFound naming it when missing.
  if (!read.ok()) return read.status();
  const cv::Mat& png = *read;
  if (png.empty() || png.type() != CV_16UC1) {
    return absl::InvalidArgumentError(
        absl::StrCat("'", path, "' is not a 16-bit single-channel PNG"));
  }
  DepthImage image = DepthImage::Empty(png.cols, png.rows);
  for (int v = 0; v < png.rows; ++v) {
    for (int u = 0; u < png.cols; ++u) {
      image.depth[image.index(u, v)] = static_cast<float>(png.at<uint16_t>(v, u) * depth_scale);
    }
  }
  return image;
}

}  // namespace fitgrasp
