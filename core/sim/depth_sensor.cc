#include "core/sim/depth_sensor.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

absl::Status Range(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    return absl::InvalidArgumentError(
        absl::StrCat("depth sensor ", field, " = ", value, "; expected ", lo, " .. ", hi));
  }
  return absl::OkStatus();
}

// Pixels with a depth jump (or a missing neighbour) to a 4-neighbour, widened by `width` pixels.
std::vector<uint8_t> EdgeMask(const DepthImage& image, double threshold, int width) {
  const int w = image.width, h = image.height;
  std::vector<uint8_t> edge(image.depth.size(), 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float z = image.depth_at(u, v);
      if (z <= 0.0f) continue;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const float zn = image.depth_at(uu, vv);
        if (zn <= 0.0f || std::abs(zn - z) > threshold) {
          edge[image.index(u, v)] = 1;
          break;
        }
      }
    }
  }
  for (int pass = 0; pass < width; ++pass) {
    std::vector<uint8_t> grown = edge;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        if (!edge[image.index(u, v)]) continue;
        if (u > 0) grown[image.index(u - 1, v)] = 1;
        if (u + 1 < w) grown[image.index(u + 1, v)] = 1;
        if (v > 0) grown[image.index(u, v - 1)] = 1;
        if (v + 1 < h) grown[image.index(u, v + 1)] = 1;
      }
    }
    edge.swap(grown);
  }
  return edge;
}

}  // namespace

absl::Status Validate(const DepthSensorOptions& o) {
  for (const absl::Status& s :
       {Range("noise_k", o.noise_k, 0.0, 1.0), Range("edge_threshold", o.edge_threshold, 1e-6, 1.0),
        Range("edge_width_px", o.edge_width_px, 0, 10),
        Range("edge_dropout", o.edge_dropout, 0.0, 1.0),
        Range("grazing_cos", o.grazing_cos, 0.0, 0.999),
        Range("random_dropout", o.random_dropout, 0.0, 1.0),
        Range("stereo_baseline", o.stereo_baseline, 0.0, 1.0),
        Range("min_range", o.min_range, 1e-3, 100.0),
        Range("max_range", o.max_range, o.min_range, 100.0)}) {
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::StatusOr<DepthImage> SimulateDepthSensor(const CameraDescription& camera,
                                               const std::vector<RenderItem>& items,
                                               const DepthSensorOptions& options) {
  if (absl::Status s = Validate(options); !s.ok()) return s;
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0) || !(camera.fy > 0) ||
      !(camera.depth_scale > 0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "camera '", camera.name, "': width, height, fx, fy and depth_scale must be > 0, got ",
        camera.width, "x", camera.height, ", fx ", camera.fx, ", fy ", camera.fy, ", depth_scale ",
        camera.depth_scale));
  }
  DepthImage image = RenderDepth(camera, items);
  DepthImage second;
  Eigen::Isometry3d X_C2C = Eigen::Isometry3d::Identity();
  if (options.stereo_baseline > 0.0) {
    // The second imager sits at +x and verges on the median depth of the view, so both imagers
    // share the field of view at the working distance.
    std::vector<float> valid;
    for (float z : image.depth) {
      if (z > 0.0f) valid.push_back(z);
    }
    double verge = 1.0;
    if (!valid.empty()) {
      std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
      verge = valid[valid.size() / 2];
    }
    CameraDescription partner = camera;
    partner.X_WC =
        camera.X_WC * Eigen::Translation3d(options.stereo_baseline, 0.0, 0.0) *
        Eigen::AngleAxisd(-std::atan2(options.stereo_baseline, verge), Eigen::Vector3d::UnitY());
    second = RenderDepth(partner, items);
    X_C2C = partner.X_WC.inverse() * camera.X_WC;
  }
  const std::vector<uint8_t> edge = EdgeMask(image, options.edge_threshold, options.edge_width_px);
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double max_units = 65535.0 * camera.depth_scale;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const size_t k = image.index(u, v);
      const double z = image.depth[k];
      // Draw every random number for every pixel, so one dropout does not shift the rest.
      const double r_edge = unit(rng), r_drop = unit(rng), noise = normal(rng);
      if (z <= 0.0) continue;
      bool drop = z < options.min_range || z > options.max_range || z > max_units;
      drop = drop || image.cos_incidence[k] < options.grazing_cos;
      drop = drop || (edge[k] && r_edge < options.edge_dropout) || r_drop < options.random_dropout;
      if (!drop && options.stereo_baseline > 0.0) {
        const Eigen::Vector3d p_C((u - camera.cx) / camera.fx * z, (v - camera.cy) / camera.fy * z,
                                  z);
        const Eigen::Vector3d p_C2 = X_C2C * p_C;
        const int u2 = static_cast<int>(std::lround(camera.fx * p_C2.x() / p_C2.z() + camera.cx));
        const int v2 = static_cast<int>(std::lround(camera.fy * p_C2.y() / p_C2.z() + camera.cy));
        if (u2 < 0 || v2 < 0 || u2 >= second.width || v2 >= second.height) {
          drop = true;
        } else {
          const double z2 = second.depth_at(u2, v2);
          drop = z2 <= 0.0 || p_C2.z() > z2 + 0.002 + 0.01 * z2;
        }
      }
      if (drop) {
        image.depth[k] = 0.0f;
        continue;
      }
      const double noisy = z + options.noise_k * z * z * noise;
      const double units = std::round(noisy / camera.depth_scale);
      image.depth[k] =
          units >= 1.0 && units <= 65535.0 ? static_cast<float>(units * camera.depth_scale) : 0.0f;
    }
  }
  return image;
}

}  // namespace fitgrasp
