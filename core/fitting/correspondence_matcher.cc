#include "core/fitting/correspondence_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fitgrasp {

Correspondences MatchCorrespondences(const Eigen::Matrix3Xd& p_C, const Eigen::Matrix3Xd& n_C,
                                     const Eigen::VectorXd& side, const SceneLevel& scene,
                                     const CorrespondenceOptions& options) {
  struct Pair {
    int sample;
    int scene;
    double d2;
  };
  const int m = static_cast<int>(p_C.cols());
  const double cos_normal = std::cos(options.min_normal_angle);
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<size_t>(m));
  // Nearest neighbour + normal filter. Filtering normals before duplicates means a facing pair
  // is never beaten to its object point by a closer, non-facing one.
  const double contact = options.contact_distance > 0.0 ? options.contact_distance
                                                        : std::max(1.5 * scene.voxel, 0.001);
  std::array<int, 2> touching = {0, 0};
  for (int i = 0; i < m; ++i) {
    const Neighbor nn = scene.index.Nearest(p_C.col(i));
    if (nn.index < 0) continue;
    if (n_C.col(i).dot(scene.normals.col(nn.index)) > cos_normal) continue;
    pairs.push_back({i, nn.index, nn.distance_squared});
    if (nn.distance_squared <= contact * contact) ++touching[side[i] < 0 ? 0 : 1];
  }
  // Duplicate filter: one finger sample per object point, the closest (ties: lower sample).
  // An epoch-stamped owner table per thread makes this O(pairs) without sorting.
  thread_local std::vector<uint32_t> stamp;
  thread_local std::vector<int> owner;
  thread_local uint32_t epoch = 0;
  if (stamp.size() < static_cast<size_t>(scene.index.size())) {
    stamp.assign(static_cast<size_t>(scene.index.size()), 0);
    owner.assign(static_cast<size_t>(scene.index.size()), -1);
    epoch = 0;
  }
  if (++epoch == 0) {
    std::fill(stamp.begin(), stamp.end(), 0);
    epoch = 1;
  }
  for (int k = 0; k < static_cast<int>(pairs.size()); ++k) {
    const size_t j = static_cast<size_t>(pairs[static_cast<size_t>(k)].scene);
    if (stamp[j] != epoch ||
        pairs[static_cast<size_t>(k)].d2 < pairs[static_cast<size_t>(owner[j])].d2) {
      stamp[j] = epoch;
      owner[j] = k;
    }
  }
  {
    size_t kept = 0;
    for (size_t k = 0; k < pairs.size(); ++k) {
      if (owner[static_cast<size_t>(pairs[k].scene)] == static_cast<int>(k))
        pairs[kept++] = pairs[k];
    }
    pairs.resize(kept);
  }
  // Distance gate, per finger: one median over both fingers would let the nearer finger's tight
  // median cut off every pair of a finger that is still approaching its side of the part.
  for (int f = 0; f < 2; ++f) {
    const double finger_side = f == 0 ? -1.0 : 1.0;
    std::vector<double> d2;
    for (const Pair& pr : pairs) {
      if (side[pr.sample] == finger_side) d2.push_back(pr.d2);
    }
    if (d2.empty()) continue;
    std::nth_element(d2.begin(), d2.begin() + static_cast<long>(d2.size() / 2), d2.end());
    const double median = std::sqrt(d2[d2.size() / 2]);
    const double gate = std::max(options.gate_voxels * scene.voxel, options.gate_median * median);
    const double gate2 = gate * gate;
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                               [&](const Pair& pr) {
                                 return side[pr.sample] == finger_side && pr.d2 > gate2;
                               }),
                pairs.end());
  }
  // Antipodal filter: keep a finger's pairs whose object normal faces away from the other
  // finger's mean object normal by at least min_antipodal_angle.
  {
    Eigen::Vector3d mean[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for (const Pair& pr : pairs) mean[side[pr.sample] < 0 ? 0 : 1] += scene.normals.col(pr.scene);
    const double cos_antipodal = std::cos(options.min_antipodal_angle);
    if (mean[0].norm() > 1e-12 && mean[1].norm() > 1e-12) {
      mean[0].normalize();
      mean[1].normalize();
      pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                                 [&](const Pair& pr) {
                                   const int other = side[pr.sample] < 0 ? 1 : 0;
                                   return scene.normals.col(pr.scene).dot(mean[other]) >
                                          cos_antipodal;
                                 }),
                  pairs.end());
    }
  }

  Correspondences out;
  out.touching = touching;
  const int n = static_cast<int>(pairs.size());
  out.p.resize(3, n);
  out.n_f.resize(3, n);
  out.q.resize(3, n);
  out.n_q.resize(3, n);
  out.side.resize(n);
  out.sample_index.resize(static_cast<size_t>(n));
  out.scene_index.resize(static_cast<size_t>(n));
  Eigen::Vector3d mean_normal[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int k = 0; k < n; ++k) {
    const Pair& pr = pairs[static_cast<size_t>(k)];
    out.p.col(k) = p_C.col(pr.sample);
    out.n_f.col(k) = n_C.col(pr.sample);
    out.q.col(k) = scene.points.col(pr.scene);
    out.n_q.col(k) = scene.normals.col(pr.scene);
    out.side[k] = side[pr.sample];
    out.sample_index[static_cast<size_t>(k)] = pr.sample;
    out.scene_index[static_cast<size_t>(k)] = pr.scene;
    const int f = side[pr.sample] < 0 ? 0 : 1;
    ++out.per_finger[static_cast<size_t>(f)];
    mean_normal[f] += out.n_q.col(k);
  }
  if (out.per_finger[0] == 0 || out.per_finger[1] == 0) {
    out.status =
        n < options.min_pairs ? MatchStatus::kTooFewPairs : MatchStatus::kFingerWithoutContact;
    return out;
  }
  if (n < options.min_pairs) {
    out.status = MatchStatus::kTooFewPairs;
    return out;
  }
  const double norm0 = mean_normal[0].norm();
  const double norm1 = mean_normal[1].norm();
  if (norm0 < 1e-12 || norm1 < 1e-12 ||
      mean_normal[0].dot(mean_normal[1]) / (norm0 * norm1) >
          std::cos(options.min_antipodal_angle)) {
    out.status = MatchStatus::kNotAntipodal;
  }
  return out;
}

}  // namespace fitgrasp
