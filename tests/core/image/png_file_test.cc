#include "core/image/png_file.h"

#include <png.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fitgrasp_png_test_" + name)).string();
}

cv::Mat Read(const std::string& path, PngPixels pixels = PngPixels::kAsStored) {
  absl::StatusOr<cv::Mat> image = ReadPng(path, pixels);
  EXPECT_TRUE(image.ok()) << image.status();
  return image.ok() ? *image : cv::Mat();
}

bool Same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(PngFileTest, SixteenBitDepthRoundTripsExactly) {
  // Depth in 0.1 mm units: every value, the extremes and both bytes' patterns, must come back.
  cv::Mat depth(7, 11, CV_16UC1);
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      depth.at<uint16_t>(v, u) = static_cast<uint16_t>((v * 9973 + u * 6553 + 1) % 65536);
    }
  }
  depth.at<uint16_t>(0, 0) = 0;
  depth.at<uint16_t>(0, 1) = 1;
  depth.at<uint16_t>(0, 2) = 256;
  depth.at<uint16_t>(0, 3) = 65535;
  const std::string path = TempPath("depth16.png");
  ASSERT_TRUE(WritePng(path, depth).ok());
  EXPECT_TRUE(Same(Read(path), depth));
  // As 8-bit BGR each sample keeps its high byte, in all three channels.
  const cv::Mat bgr = Read(path, PngPixels::kBgr8);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 3), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 2), cv::Vec3b(1, 1, 1));
}

TEST(PngFileTest, ColourKeepsOpenCvsBgrOrderAndGrayBecomesBgr) {
  cv::Mat bgr(5, 4, CV_8UC3, cv::Scalar(10, 120, 250));  // B, G, R.
  bgr.at<cv::Vec3b>(4, 3) = cv::Vec3b(1, 2, 3);
  const std::string path = TempPath("bgr.png");
  ASSERT_TRUE(WritePng(path, bgr).ok());
  EXPECT_TRUE(Same(Read(path), bgr));
  EXPECT_TRUE(Same(Read(path, PngPixels::kBgr8), bgr));

  cv::Mat bgra(3, 3, CV_8UC4, cv::Scalar(10, 20, 30, 40));
  ASSERT_TRUE(WritePng(TempPath("bgra.png"), bgra).ok());
  EXPECT_TRUE(Same(Read(TempPath("bgra.png")), bgra));
  EXPECT_TRUE(Same(Read(TempPath("bgra.png"), PngPixels::kBgr8),
                   cv::Mat(3, 3, CV_8UC3, cv::Scalar(10, 20, 30))));

  cv::Mat gray(2, 6, CV_8UC1, cv::Scalar(77));
  ASSERT_TRUE(WritePng(TempPath("gray.png"), gray).ok());
  EXPECT_TRUE(Same(Read(TempPath("gray.png")), gray));
  EXPECT_TRUE(Same(Read(TempPath("gray.png"), PngPixels::kBgr8),
                   cv::Mat(2, 6, CV_8UC3, cv::Scalar(77, 77, 77))));
}

TEST(PngFileTest, ReadsTheBundledScenesDepthPngsWrittenByOpenCv) {
  // data/demo/scene was written with cv::imwrite: 640 x 480, 16-bit, 0.1 mm units, the bin seen
  // from 0.55-0.75 m (or 0 where the sensor dropped the pixel).
  const cv::Mat depth = Read(testing::SourcePath("data/demo/scene/depth_0.png"));
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.cols, 640);
  ASSERT_EQ(depth.rows, 480);
  int in_range = 0;
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      const int d = depth.at<uint16_t>(v, u);
      in_range += d >= 5500 && d <= 7500;
    }
  }
  EXPECT_GT(in_range, 0.8 * static_cast<double>(depth.total()));
}

TEST(PngFileTest, BadInputsAreClearErrors) {
  const absl::StatusOr<cv::Mat> missing = ReadPng(TempPath("no_such.png"));
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("no_such.png"), std::string::npos);

  const std::string text = TempPath("text.png");
  std::ofstream(text) << "not an image at all";
  const absl::StatusOr<cv::Mat> not_png = ReadPng(text);
  EXPECT_EQ(not_png.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(not_png.status().message().find("is not a PNG"), std::string::npos);

  // A PNG cut short in its pixel data: libpng's reason, not a crash.
  const std::string whole = TempPath("whole.png");
  ASSERT_TRUE(WritePng(whole, cv::Mat(64, 64, CV_8UC3, cv::Scalar(1, 2, 3))).ok());
  const std::string cut = TempPath("cut.png");
  std::filesystem::copy_file(whole, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, 60);
  const absl::StatusOr<cv::Mat> truncated = ReadPng(cut);
  EXPECT_EQ(truncated.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(truncated.status().message().find("cut.png"), std::string::npos);

  // A header asking for 20000 x 20000 16-bit RGBA (3.2 GB), one row given: refused unread.
  const std::string huge = TempPath("huge.png");
  {
    FILE* f = std::fopen(huge.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, 20000, 20000, 16, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 0);  // Stored: the first row flushes an IDAT chunk.
    png_write_info(png, info);
    const std::vector<png_byte> row(20000 * 8, 0);
    png_write_row(png, row.data());
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
  }
  const absl::StatusOr<cv::Mat> too_big = ReadPng(huge);
  EXPECT_EQ(too_big.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(too_big.status().message().find("larger than 1 GiB"), std::string::npos)
      << too_big.status();

  const absl::Status floats = WritePng(TempPath("f.png"), cv::Mat(2, 2, CV_32FC1));
  EXPECT_EQ(floats.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(floats.message().find("1 channels"), std::string::npos) << floats;
  EXPECT_EQ(WritePng(TempPath("e.png"), cv::Mat()).code(), absl::StatusCode::kInvalidArgument);

  const absl::Status nowhere =
      WritePng(TempPath("no_such_dir/x.png"), cv::Mat(2, 2, CV_8UC1, cv::Scalar(0)));
  EXPECT_EQ(nowhere.code(), absl::StatusCode::kInternal);
  EXPECT_NE(nowhere.message().find("no_such_dir/x.png"), std::string::npos) << nowhere;
}

}  // namespace
}  // namespace fitgrasp
