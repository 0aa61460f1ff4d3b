#include "core/planning/side_completion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

namespace fitgrasp {

PointCloud CompleteOccludedSides(const PointCloud& cloud, const PlaneFit& plane,
                                 const SideCompletionOptions& options) {
  PointCloud out;
  out.frame_id = cloud.frame_id;
  if (!options.enabled || cloud.size() == 0 || !cloud.has_normals()) return out;
  // "Up": the plane normal turned toward the sensor.
  const Eigen::Vector3d sensor = cloud.sensor_origin.value_or(Eigen::Vector3d::Zero());
  Eigen::Vector3d up = plane.normal;
  double offset = plane.offset;
  if (up.dot(sensor) + offset < 0.0) {
    up = -up;
    offset = -offset;
  }
  const Eigen::Vector3d u =
      (std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
          .cross(up)
          .normalized();
  const Eigen::Vector3d v = up.cross(u);
  // Height map: highest point per cell (cells of points above the plane only).
  const double cell = options.cell;
  double u_min = std::numeric_limits<double>::infinity(), v_min = u_min, u_max = -u_min,
         v_max = -u_min;
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    u_min = std::min(u_min, p.dot(u));
    u_max = std::max(u_max, p.dot(u));
    v_min = std::min(v_min, p.dot(v));
    v_max = std::max(v_max, p.dot(v));
  }
  const int nu = static_cast<int>((u_max - u_min) / cell) + 1;
  const int nv = static_cast<int>((v_max - v_min) / cell) + 1;
  if (static_cast<int64_t>(nu) * nv > 20'000'000) return out;  // Not a bin: leave it alone.
  std::vector<int> top(static_cast<size_t>(nu) * static_cast<size_t>(nv), -1);
  std::vector<float> height(top.size(), 0.0f);  // 0 = floor level or unseen.
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    const double h = up.dot(p) + offset;
    if (h < options.min_step) continue;
    const int a = std::clamp(static_cast<int>((p.dot(u) - u_min) / cell), 0, nu - 1);
    const int b = std::clamp(static_cast<int>((p.dot(v) - v_min) / cell), 0, nv - 1);
    const size_t k = static_cast<size_t>(b) * static_cast<size_t>(nu) + static_cast<size_t>(a);
    if (top[k] < 0 || h > height[k]) {
      top[k] = i;
      height[k] = static_cast<float>(h);
    }
  }
  const double cos_tilt = std::cos(options.max_edge_tilt);
  const int da[4] = {1, -1, 0, 0}, db[4] = {0, 0, 1, -1};
  std::vector<Eigen::Vector3d> points, normals;
  std::vector<int32_t> labels;
  for (int b = 0; b < nv; ++b) {
    for (int a = 0; a < nu; ++a) {
      const size_t k = static_cast<size_t>(b) * static_cast<size_t>(nu) + static_cast<size_t>(a);
      if (top[k] < 0) continue;
      const int i = top[k];
      if (cloud.normals.col(i).dot(up) < cos_tilt) continue;  // Not a top face: no sharp edge.
      const double h = height[k];
      for (int d = 0; d < 4; ++d) {
        // An edge has face behind it: the cell opposite the drop is seen at about this height
        // (ragged rows of cells along an edge would otherwise sprout sideways walls).
        const int ab = a - da[d], bb = b - db[d];
        if (ab < 0 || bb < 0 || ab >= nu || bb >= nv) continue;
        const size_t kb =
            static_cast<size_t>(bb) * static_cast<size_t>(nu) + static_cast<size_t>(ab);
        if (top[kb] < 0 || std::abs(height[kb] - h) > options.min_step) continue;
        // A cliff: the next cell is empty or lower by min_step; the wall goes down to the
        // highest level seen within the look-ahead (the floor when nothing is seen).
        double beyond = -1.0;
        bool inside = true;
        bool cliff = true;
        for (int s = 1; s <= options.look_ahead_cells && inside; ++s) {
          const int a2 = a + s * da[d], b2 = b + s * db[d];
          if (a2 < 0 || b2 < 0 || a2 >= nu || b2 >= nv) {
            inside = false;
            break;
          }
          const size_t k2 =
              static_cast<size_t>(b2) * static_cast<size_t>(nu) + static_cast<size_t>(a2);
          if (top[k2] < 0) continue;
          if (s == 1 && height[k2] > h - options.min_step) cliff = false;
          beyond = std::max(beyond, static_cast<double>(height[k2]));
        }
        if (!inside || !cliff) continue;
        const double low = std::max(0.0, beyond);
        if (h - low < options.min_step) continue;
        // A wall at the cell border, from the top down to the lower level.
        const Eigen::Vector3d out_dir = da[d] * u + db[d] * v;
        const Eigen::Vector3d p_top = cloud.points.col(i);
        const Eigen::Vector3d base = p_top - (up.dot(p_top) + offset) * up + 0.5 * cell * out_dir;
        for (double z = h - options.spacing; z > low; z -= options.spacing) {
          points.push_back(base + z * up);
          normals.push_back(out_dir);
          labels.push_back(kVirtualPointLabel);
        }
      }
    }
  }
  out.points.resize(3, static_cast<Eigen::Index>(points.size()));
  out.normals.resize(3, static_cast<Eigen::Index>(points.size()));
  for (size_t k = 0; k < points.size(); ++k) {
    out.points.col(static_cast<Eigen::Index>(k)) = points[k];
    out.normals.col(static_cast<Eigen::Index>(k)) = normals[k];
  }
  out.labels = std::move(labels);
  out.sensor_origin = cloud.sensor_origin;
  return out;
}

}  // namespace fitgrasp
