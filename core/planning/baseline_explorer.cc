#include "core/planning/baseline_explorer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

#include "core/planning/kmeans.h"

namespace fitgrasp {

absl::Status BaselineExplorer::Start(const PlanningScene& scene, double start_width,
                                     double fingertip_extent, uint64_t seed) {
  if (options_.clusters < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("explorer.clusters must be >= 1, got ", options_.clusters));
  }
  const PointCloud& region = scene.seed_region();
  const KMeansResult km =
      KMeans(region.points, options_.clusters, seed, options_.kmeans_iterations);
  anchors_.clear();
  principal_axes_.clear();
  depths_.clear();
  members_.assign(static_cast<size_t>(km.centers.cols()), {});
  for (int i = 0; i < region.size(); ++i) {
    members_[static_cast<size_t>(km.assignment[static_cast<size_t>(i)])].push_back(i);
  }
  std::erase_if(members_, [](const std::vector<int>& m) { return m.empty(); });
  region_ = &region;
  floor_ = scene.support_plane();
  fingertip_extent_ = fingertip_extent;
  for (Eigen::Index c = 0; c < km.centers.cols(); ++c) {
    if (km.sizes[static_cast<size_t>(c)] == 0) continue;
    // Snap the centre to the nearest region point: a centroid of a curved patch can float in air.
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < region.size(); ++i) {
      if (km.assignment[static_cast<size_t>(i)] != c) continue;
      const double d = (region.points.col(i) - km.centers.col(c)).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    anchors_.push_back(
        CentreAcrossApproach(region.points, region.points.col(best), options_.pose.approach_axis_C,
                             options_.pose.neighbourhood_radius, options_.pose.centre_steps));
    principal_axes_.push_back(
        PrincipalAxis(region.points, anchors_.back(), options_.pose.neighbourhood_radius));
    depths_.push_back(DepthAt(anchors_.back()));
  }
  pulls_.assign(anchors_.size(), 0);
  pending_.assign(anchors_.size(), 0);
  regret_sum_.assign(anchors_.size(), 0.0);
  total_pulls_ = 0;
  next_index_ = 0;
  width_ = start_width;
  rng_.seed(seed ^ 0x9e3779b97f4a7c15ULL);
  return absl::OkStatus();
}

double BaselineExplorer::DepthAt(const Eigen::Vector3d& p_C) const {
  if (!floor_) return options_.pose.depth;
  // Height above the floor, measured toward the sensor.
  const double h = floor_->normal.dot(p_C) + floor_->offset;  // Oriented toward the sensor.
  if (h <= 0.0) return options_.pose.depth;
  return std::min(h - std::max(0.5 * h, fingertip_extent_ + options_.pose.floor_clearance),
                  options_.pose.max_floor_depth);
}

double BaselineExplorer::mean_regret(int arm) const {
  const int n = pulls_[static_cast<size_t>(arm)];
  return n > 0 ? regret_sum_[static_cast<size_t>(arm)] / n : 0.0;
}

int BaselineExplorer::ChooseArm() const {
  // Untried centres first (counting seeds already proposed but not reported).
  for (size_t k = 0; k < anchors_.size(); ++k) {
    if (pulls_[k] + pending_[k] == 0) return static_cast<int>(k);
  }
  const double log_n = std::log(std::max(1, total_pulls_ + 1));
  int best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < anchors_.size(); ++k) {
    const int n = pulls_[k] + pending_[k];
    const double mean = pulls_[k] > 0 ? regret_sum_[k] / pulls_[k] : 0.0;
    const double value = mean - options_.exploration * std::sqrt(2.0 * log_n / n);
    if (value < best_value) {
      best_value = value;
      best = static_cast<int>(k);
    }
  }
  return best;
}

std::vector<Seed> BaselineExplorer::Propose(int n) {
  std::vector<Seed> seeds;
  if (anchors_.empty()) return seeds;
  for (int i = 0; i < n; ++i) {
    const int arm = ChooseArm();
    ++pending_[static_cast<size_t>(arm)];
    Seed s;
    s.index = next_index_++;
    s.region = arm;
    s.width = width_;
    const std::array<uint64_t, 4> bits = {rng_(), rng_(), rng_(), rng_()};
    const uint64_t pick = rng_();
    const size_t k = static_cast<size_t>(arm);
    SeedPoseOptions pose = options_.pose;
    if (options_.sample_members && pulls_[k] + pending_[k] > 1) {
      // Later pulls start at a random point of the centre's cluster: ISF leaves a part's free
      // directions (along a shaft, around a ring) where it started, so one start point per
      // region would give the same grasp again and again.
      const std::vector<int>& m = members_[k];
      const Eigen::Vector3d p = CentreAcrossApproach(
          region_->points, region_->points.col(m[pick % m.size()]), options_.pose.approach_axis_C,
          options_.pose.neighbourhood_radius, options_.pose.centre_steps);
      pose.depth = DepthAt(p);
      s.X_CG = SampleSeedPose(
          p, pose, bits, PrincipalAxis(region_->points, p, options_.pose.neighbourhood_radius));
    } else {
      pose.depth = depths_[k];
      s.X_CG = SampleSeedPose(anchors_[k], pose, bits, principal_axes_[k]);
    }
    seeds.push_back(s);
  }
  return seeds;
}

void BaselineExplorer::Report(const Seed& seed, double regret) {
  if (seed.region < 0 || seed.region >= num_regions()) return;
  const size_t k = static_cast<size_t>(seed.region);
  if (pending_[k] > 0) --pending_[k];
  ++pulls_[k];
  ++total_pulls_;
  regret_sum_[k] += std::clamp(regret, 0.0, 1.0);
}

}  // namespace fitgrasp
