#include "core/sim/depth_png.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fitgrasp_depth_png_" + name)).string();
}

TEST(DepthPngTest, QuantisedDepthRoundTripsExactly) {
  DepthImage image = DepthImage::Empty(7, 5);
  for (size_t k = 0; k < image.depth.size(); ++k) {
    image.depth[k] =
        k % 4 == 0 ? 0.0f : static_cast<float>(static_cast<double>(5000 + 37 * k) * 1e-4);
  }
  const std::string path = TempPath("roundtrip.png");

  ASSERT_TRUE(SaveDepthPng(path, image, 1e-4).ok());
  const absl::StatusOr<DepthImage> back = LoadDepthPng(path, 1e-4);

  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->width, 7);
  EXPECT_EQ(back->height, 5);
  EXPECT_EQ(back->depth, image.depth);
}

TEST(DepthPngTest, MissingFileIsNotFound) {
  const absl::StatusOr<DepthImage> image = LoadDepthPng(TempPath("missing.png"), 1e-4);

  EXPECT_EQ(image.status().code(), absl::StatusCode::kNotFound);
}

TEST(DepthPngTest, NonPngIsInvalidArgument) {
  const std::string path = TempPath("text.png");
  std::ofstream(path) << "not an image";

  const absl::StatusOr<DepthImage> image = LoadDepthPng(path, 1e-4);

  EXPECT_EQ(image.status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace fitgrasp
