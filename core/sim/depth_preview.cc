#include "core/sim/depth_preview.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/image/png_file.h"

namespace fitgrasp {

absl::Status SaveDepthPreview(const std::string& path, const std::vector<DepthImage>& images,
                              const std::vector<std::string>& titles) {
  if (images.empty()) return absl::InvalidArgumentError("depth preview needs at least one image");
  std::vector<float> all, parts;
  for (const DepthImage& image : images) {
    for (size_t k = 0; k < image.depth.size(); ++k) {
      const float z = image.depth[k];
      if (z <= 0.0f) continue;
      all.push_back(z);
      if (k < image.label.size() && image.label[k] >= 0) parts.push_back(z);
    }
  }
  if (all.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("depth preview '", path, "': no return at all"));
  }
  std::sort(all.begin(), all.end());
  std::sort(parts.begin(), parts.end());
  const std::vector<float>& top = parts.empty() ? all : parts;
  const float near = top[top.size() / 50], far = all[all.size() - 1 - all.size() / 50];
  const float span = std::max(far - near, 1e-3f);
  constexpr int kGap = 8, kBanner = 28;
  int width = 0, height = 0;
  for (const DepthImage& image : images) {
    width += image.width + (width > 0 ? kGap : 0);
    height = std::max(height, image.height);
  }
  cv::Mat canvas(height + kBanner, width, CV_8UC3, cv::Scalar(40, 40, 40));
  int x0 = 0;
  for (size_t i = 0; i < images.size(); ++i) {
    const DepthImage& image = images[i];
    cv::Mat gray(image.height, image.width, CV_8UC1);
    cv::Mat valid(image.height, image.width, CV_8UC1);
    for (int v = 0; v < image.height; ++v) {
      for (int u = 0; u < image.width; ++u) {
        const float z = image.depth_at(u, v);
        const float t = std::clamp((far - z) / span, 0.0f, 1.0f);  // Near = 1 = red in jet.
        gray.at<uint8_t>(v, u) = static_cast<uint8_t>(255.0f * t);
        valid.at<uint8_t>(v, u) = z > 0.0f ? 255 : 0;
      }
    }
    cv::Mat colour;
    cv::applyColorMap(gray, colour, cv::COLORMAP_JET);
    colour.setTo(cv::Scalar(0, 0, 0), valid == 0);
    colour.copyTo(canvas(cv::Rect(x0, kBanner, image.width, image.height)));
    const std::string title = i < titles.size() ? titles[i] : absl::StrCat("camera ", i);
    cv::putText(canvas, title, cv::Point(x0 + 6, 20), cv::FONT_HERSHEY_SIMPLEX, 0.6,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    x0 += image.width + kGap;
  }
  const std::string range = absl::StrFormat("jet: red %.3f m .. blue %.3f m", near, far);
  cv::putText(canvas, range, cv::Point(std::max(0, width - 300), 20), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(220, 220, 220), 1, cv::LINE_AA);
  return WritePng(path, canvas);
}

}  // namespace fitgrasp
