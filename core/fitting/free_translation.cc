#include "core/fitting/free_translation.h"

#include <Eigen/Eigenvalues>

namespace fitgrasp {

std::vector<Eigen::Vector3d> FindFreeTranslations(const Correspondences& c, double max_ratio) {
  std::vector<Eigen::Vector3d> free;
  if (c.size() < 6) return free;
  const Eigen::Matrix3d H = c.n_q * c.n_q.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
  const double largest = eig.eigenvalues()[2];
  if (!(largest > 0.0)) return free;
  for (int i = 0; i < 3; ++i) {
    if (eig.eigenvalues()[i] <= max_ratio * largest) {
      free.push_back(eig.eigenvectors().col(i).normalized());
    }
  }
  return free;
}

std::vector<Eigen::Vector3d> FreeTranslationsOfFit(const GripperModel& gripper,
                                                   const ScenePyramid& scene, const IsfResult& fit,
                                                   const IsfOptions& isf,
                                                   const FreeTranslationOptions& options) {
  if (!fit.ok()) return {};
  const Correspondences pairs = Level0Pairs(gripper, scene, fit.X_CG, fit.width, isf);
  if (pairs.status != MatchStatus::kOk) return {};
  return FindFreeTranslations(pairs, options.max_ratio);
}

std::vector<SlidFit> SlideFit(const GripperModel& gripper, const ScenePyramid& scene,
                              const IsfResult& fit, const std::vector<Eigen::Vector3d>& offsets,
                              const IsfOptions& isf) {
  std::vector<SlidFit> members;
  if (!fit.ok()) return members;
  for (const Eigen::Vector3d& offset : offsets) {
    Eigen::Isometry3d X_CG = fit.X_CG;
    X_CG.translation() += offset;
    IsfResult moved = RescoreMovedFit(gripper, scene, fit, X_CG, fit.width, isf);
    if (moved.ok()) members.push_back({offset, std::move(moved)});
  }
  return members;
}

}  // namespace fitgrasp
