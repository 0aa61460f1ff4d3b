#pragma once

#include <optional>
#include <random>
#include <vector>

#include "core/planning/explorer.h"

namespace fitgrasp {

/// Options of the baseline explorer (paper Sec. III-B.2, ISF-NOTES §5).
struct BaselineExplorerOptions {
  int clusters = 6;  ///< K of the k-means partition of the region.
  int kmeans_iterations = 20;
  /// UCB exploration weight λ: try every centre once, then argmin mean_regret − λ·√(2 ln n / n_k).
  double exploration = 0.5;
  SeedPoseOptions pose = {};
  /// Past the paper: the first seed of a centre starts at the centre, later ones at a random
  /// point of its cluster (false: always at the centre, as in the paper).
  bool sample_members = true;
};

/// Baseline-ISF's explorer: the region's points are split into K k-means clusters; each centre
/// (snapped to its nearest surface point) is an arm of a bandit over regret. Every seed starts
/// at the minimum-UCB centre with a random orientation inside the approach cone.
class BaselineExplorer final : public Explorer {
 public:
  explicit BaselineExplorer(const BaselineExplorerOptions& options = {}) : options_(options) {}

  std::string name() const override { return "baseline"; }
  absl::Status Start(const PlanningScene& scene, double start_width, double fingertip_extent,
                     uint64_t seed) override;
  std::vector<Seed> Propose(int n) override;
  void Report(const Seed& seed, double regret) override;
  int num_regions() const override { return static_cast<int>(anchors_.size()); }

  /// Region anchors (3xK, frame C) and per-arm statistics, for diagnostics and pictures.
  const std::vector<Eigen::Vector3d>& anchors() const { return anchors_; }
  const std::vector<int>& pulls() const { return pulls_; }
  double mean_regret(int arm) const;

 private:
  int ChooseArm() const;
  double DepthAt(const Eigen::Vector3d& p_C) const;  // Seed depth for a start at p_C.

  BaselineExplorerOptions options_;
  std::vector<Eigen::Vector3d> anchors_;
  std::vector<std::optional<Eigen::Vector3d>> principal_axes_;
  std::vector<double> depths_;             // Seed depth per anchor (see SeedPoseOptions::depth).
  std::vector<std::vector<int>> members_;  // Region point indices per anchor's cluster.
  const PointCloud* region_ = nullptr;     // The scene's seed region (outlives the request).
  std::optional<PlaneFit> floor_;
  double fingertip_extent_ = 0.0;
  std::vector<int> pulls_;
  std::vector<int> pending_;
  std::vector<double> regret_sum_;
  int total_pulls_ = 0;
  int next_index_ = 0;
  double width_ = 0.0;
  std::mt19937_64 rng_;
};

}  // namespace fitgrasp
