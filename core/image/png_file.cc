#include "core/image/png_file.h"

#include <png.h>

#include <bit>
#include <cerrno>
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

// The largest width or height read (libpng's user limit).
constexpr png_uint_32 kMaxSide = 32768;
// The most pixel memory a read may ask for (a 32768 x 32768 16-bit BGRA header would be 8 GiB).
constexpr size_t kMaxBytes = size_t{1} << 30;
// zlib level: the fastest, as OpenCV's PNG writer defaults to (depth PNGs compress well anyway).
constexpr int kCompressionLevel = 1;

// libpng's message for the failure that ended a read or write.
struct PngError {
  char message[256] = "unknown libpng error";
};

[[noreturn]] void OnError(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof error->message, "%s", message);
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<FILE, FileCloser>;

// libpng's error handling jumps back to the setjmp below: these two functions keep no object
// with a destructor alive across it.
bool WriteRows(FILE* file, const cv::Mat& image, int bit_depth, int color_type, PngError* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, OnError, OnWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, kCompressionLevel);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if ((color_type & PNG_COLOR_MASK_COLOR) != 0) png_set_bgr(png);  // OpenCV's channel order.
  if (bit_depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  for (int r = 0; r < image.rows; ++r) png_write_row(png, image.ptr<png_byte>(r));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool ReadRows(FILE* file, PngPixels pixels, cv::Mat* out, PngError* error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, OnError, OnWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_read_info(png, info);
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (pixels == PngPixels::kBgr8) {
    if (bit_depth == 16) png_set_strip_16(png);
    if ((color_type & PNG_COLOR_MASK_ALPHA) != 0) png_set_strip_alpha(png);
    if ((color_type & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
  } else {
    const bool transparency = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    if (transparency) png_set_tRNS_to_alpha(png);
    // Gray with alpha becomes BGRA: OpenCV has no use for two channels.
    if ((color_type & PNG_COLOR_MASK_COLOR) == 0 &&
        ((color_type & PNG_COLOR_MASK_ALPHA) != 0 || transparency)) {
      png_set_gray_to_rgb(png);
    }
    if (bit_depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  }
  png_set_bgr(png);
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int channels = png_get_channels(png, info);
  const int depth = png_get_bit_depth(png, info) == 16 ? CV_16U : CV_8U;
  if (static_cast<size_t>(png_get_rowbytes(png, info)) * png_get_image_height(png, info) >
      kMaxBytes) {
    png_error(png, "image larger than 1 GiB");
  }
  out->create(static_cast<int>(png_get_image_height(png, info)),
              static_cast<int>(png_get_image_width(png, info)), CV_MAKETYPE(depth, channels));
  for (int pass = 0; pass < passes; ++pass) {
    for (int r = 0; r < out->rows; ++r) png_read_row(png, out->ptr<png_byte>(r), nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

absl::Status WritePng(const std::string& path, const cv::Mat& image) {
  if (image.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("no PNG written to '", path, "': empty image"));
  }
  int bit_depth = 8;
  int color_type = PNG_COLOR_TYPE_GRAY;
  switch (image.type()) {
    case CV_8UC1:
      break;
    case CV_16UC1:
      bit_depth = 16;
      break;
    case CV_8UC3:
      color_type = PNG_COLOR_TYPE_RGB;
      break;
    case CV_8UC4:
      color_type = PNG_COLOR_TYPE_RGB_ALPHA;
      break;
    default:
      return absl::InvalidArgumentError(absl::StrCat(
          "no PNG written to '", path, "': OpenCV type ", image.type(), " (depth ", image.depth(),
          ", ", image.channels(), " channels); PNGs hold 8-bit gray, BGR or BGRA or 16-bit gray"));
  }
  errno = 0;
  File file(std::fopen(path.c_str(), "wb"));
  if (file == nullptr) {
    return absl::InternalError(
        absl::StrCat("could not write PNG '", path, "': ", std::strerror(errno)));
  }
  PngError error;
  if (!WriteRows(file.get(), image, bit_depth, color_type, &error)) {
    return absl::InternalError(absl::StrCat("could not write PNG '", path, "': ", error.message));
  }
  if (std::fclose(file.release()) != 0) {
    return absl::InternalError(
        absl::StrCat("could not write PNG '", path, "': ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

absl::StatusOr<cv::Mat> ReadPng(const std::string& path, PngPixels pixels) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return absl::NotFoundError(absl::StrCat("PNG not found: '", path, "'"));
  }
  const File file(std::fopen(path.c_str(), "rb"));
  if (file == nullptr) {
    return absl::NotFoundError(
        absl::StrCat("cannot open PNG '", path, "': ", std::strerror(errno)));
  }
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' is not a PNG file"));
  }
  cv::Mat image;
  PngError error;
  if (!ReadRows(file.get(), pixels, &image, &error)) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot read PNG '", path, "': ", error.message));
  }
  return image;
}

}  // namespace fitgrasp
