# fitgrasp_image: PNG files for OpenCV images (libpng; core/image/png_file.h says why not
# OpenCV's imgcodecs).
fitgrasp_add_library(fitgrasp_image
  SOURCES png_file.cc
  PUBLIC_DEPS opencv_core absl::status absl::statusor
  PRIVATE_DEPS PNG::PNG absl::strings)
