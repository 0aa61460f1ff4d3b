#include "core/sim/depth_renderer.h"

#include <algorithm>
#include <cmath>

namespace fitgrasp {
namespace {

double EdgeFunction(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
}

// Pixels of the convex polygon `uv` (screen space) get the depth of the plane n·p = plane along
// their rays, where nearer than what the image holds.
void RasterizePolygon(const CameraDescription& camera, const std::vector<Eigen::Vector2d>& uv,
                      const Eigen::Vector3d& n, double plane, double near, int32_t label,
                      DepthImage* image) {
  for (size_t f = 1; f + 1 < uv.size(); ++f) {
    const Eigen::Vector2d& ua = uv[0];
    const Eigen::Vector2d& ub = uv[f];
    const Eigen::Vector2d& uc = uv[f + 1];
    const double area = EdgeFunction(ua, ub, uc);
    if (std::abs(area) < 1e-12) continue;  // Seen edge-on.
    const double sign = area > 0 ? 1.0 : -1.0;
    const double lo_u = std::min({ua.x(), ub.x(), uc.x()}),
                 hi_u = std::max({ua.x(), ub.x(), uc.x()});
    const double lo_v = std::min({ua.y(), ub.y(), uc.y()}),
                 hi_v = std::max({ua.y(), ub.y(), uc.y()});
    if (hi_u < 0 || hi_v < 0 || lo_u > camera.width - 1 || lo_v > camera.height - 1) continue;
    const int u0 = std::max(0, static_cast<int>(std::ceil(lo_u)));
    const int u1 = std::min(camera.width - 1, static_cast<int>(std::floor(hi_u)));
    const int v0 = std::max(0, static_cast<int>(std::ceil(lo_v)));
    const int v1 = std::min(camera.height - 1, static_cast<int>(std::floor(hi_v)));
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const Eigen::Vector2d p(u, v);
        if (sign * EdgeFunction(ua, ub, p) < 0 || sign * EdgeFunction(ub, uc, p) < 0 ||
            sign * EdgeFunction(uc, ua, p) < 0) {
          continue;
        }
        const Eigen::Vector3d ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
        const double denom = n.dot(ray);
        if (std::abs(denom) < 1e-12) continue;
        const double z = plane / denom;
        const size_t k = image->index(u, v);
        if (!(z > near) || (image->depth[k] > 0.0f && z >= image->depth[k])) continue;
        image->depth[k] = static_cast<float>(z);
        image->label[k] = label;
        image->cos_incidence[k] = static_cast<float>(std::abs(denom) / ray.norm());
      }
    }
  }
}

// The part of triangle (a, b, c) in front of the plane z = near (Sutherland-Hodgman).
std::vector<Eigen::Vector3d> ClipNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c, double near) {
  const Eigen::Vector3d in[3] = {a, b, c};
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& p = in[i];
    const Eigen::Vector3d& q = in[(i + 1) % 3];
    const bool p_in = p.z() >= near, q_in = q.z() >= near;
    if (p_in) out.push_back(p);
    if (p_in != q_in) out.push_back(p + (near - p.z()) / (q.z() - p.z()) * (q - p));
  }
  return out;
}

}  // namespace

DepthImage RenderDepth(const CameraDescription& camera, const std::vector<RenderItem>& items,
                       const DepthRenderOptions& options) {
  DepthImage image = DepthImage::Empty(camera.width, camera.height);
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  auto project = [&camera](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(camera.fx * p.x() / p.z() + camera.cx,
                           camera.fy * p.y() / p.z() + camera.cy);
  };
  std::vector<Eigen::Vector2d> polygon;
  for (const RenderItem& item : items) {
    if (item.mesh == nullptr || item.mesh->empty()) continue;
    const Eigen::Isometry3d X_CM = X_CW * item.X_WM;
    const Eigen::Matrix3Xd p_C = X_CM * item.mesh->vertices;
    for (const Eigen::Vector3i& t : item.mesh->triangles) {
      const Eigen::Vector3d a = p_C.col(t[0]), b = p_C.col(t[1]), c = p_C.col(t[2]);
      const double near = options.near;
      if (a.z() < near && b.z() < near && c.z() < near) continue;
      Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.squaredNorm() == 0.0) continue;
      n.normalize();
      polygon.clear();
      if (a.z() >= near && b.z() >= near && c.z() >= near) {
        polygon = {project(a), project(b), project(c)};
      } else {
        for (const Eigen::Vector3d& p : ClipNear(a, b, c, near)) polygon.push_back(project(p));
      }
      RasterizePolygon(camera, polygon, n, n.dot(a), near, item.label, &image);
    }
  }
  return image;
}

}  // namespace fitgrasp
