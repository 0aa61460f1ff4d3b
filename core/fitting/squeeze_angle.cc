#include "core/fitting/squeeze_angle.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fitgrasp {

std::optional<double> SqueezeAngle(const Correspondences& pairs, double release_sign) {
  std::array<Eigen::Vector3d, 2> q = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> n = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<int, 2> count = {0, 0};
  for (int i = 0; i < pairs.size(); ++i) {
    const size_t f = pairs.side[i] < 0.0 ? 0 : 1;
    q[f] += pairs.q.col(i);
    n[f] += pairs.n_q.col(i);
    ++count[f];
  }
  if (count[0] == 0 || count[1] == 0) return std::nullopt;
  const Eigen::Vector3d line = q[1] / count[1] - q[0] / count[0];
  if (line.norm() <= 0.0 || n[0].norm() <= 0.0 || n[1].norm() <= 0.0) return std::nullopt;
  // Finger −y pushes along +line (external grip), finger +y along −line; each into its surface.
  const Eigen::Vector3d push = release_sign * line.normalized();
  const auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  };
  return std::max(angle(push, -n[0].normalized()), angle(-push, -n[1].normalized()));
}

}  // namespace fitgrasp
