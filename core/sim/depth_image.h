#pragma once

#include <cstdint>
#include <vector>

namespace fitgrasp {

/// What one depth camera sees, row-major (pixel (u, v) at index v·width + u; u right, v down).
struct DepthImage {
  int width = 0;
  int height = 0;
  /// Depth along the optical axis (the z of the camera frame C), metres; 0 = no return.
  std::vector<float> depth;
  /// Label of the surface behind each pixel: the scene object id, -1 = bin or background.
  std::vector<int32_t> label;
  /// |cos| of the angle between the viewing ray and the surface normal (1 = head-on), 0 where
  /// nothing was hit.
  std::vector<float> cos_incidence;

  /// An image of `w` x `h` pixels with no returns.
  static DepthImage Empty(int w, int h) {
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    return {w, h, std::vector<float>(n, 0.0f), std::vector<int32_t>(n, -1),
            std::vector<float>(n, 0.0f)};
  }
  size_t index(int u, int v) const {
    return static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u);
  }
  float depth_at(int u, int v) const { return depth[index(u, v)]; }
  int valid_count() const {
    int n = 0;
    for (float z : depth) n += z > 0.0f ? 1 : 0;
    return n;
  }
};

}  // namespace fitgrasp
