#include "core/fitting/bore_centre.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "core/geometry/circle_fit.h"

namespace fitgrasp {

std::optional<Eigen::Vector3d> BoreCentre(const ScenePyramid& scene, const Eigen::Isometry3d& X_CG,
                                          double radius, double z_min_G, double z_max_G,
                                          const BoreCentreOptions& options) {
  if (!(radius > 0.0) || !(z_max_G >= z_min_G) || scene.num_levels() == 0) return std::nullopt;
  const SceneLevel& level = scene.level(0);
  const double outer = radius + options.radial_band;
  const double reach = std::hypot(outer, std::max(std::abs(z_min_G), std::abs(z_max_G)));
  const Eigen::Isometry3d X_GC = X_CG.inverse();
  std::vector<Eigen::Vector2d> wall;
  for (const Neighbor& n : level.index.WithinRadius(X_CG.translation(), reach)) {
    const Eigen::Vector3d p_G = X_GC * level.points.col(n.index);
    if (p_G.z() < z_min_G || p_G.z() > z_max_G) continue;
    const double rho = p_G.head<2>().norm();
    if (std::abs(rho - radius) > options.radial_band) continue;
    // A wall faces across the approach; a ring's top face (within the band at its rim) does not.
    if (std::abs(X_GC.linear().row(2).dot(level.normals.col(n.index))) > options.max_normal_z) {
      continue;
    }
    wall.push_back(p_G.head<2>());
  }
  if (static_cast<int>(wall.size()) < options.min_points) return std::nullopt;
  const double cos_chord = std::cos(options.chord_angle);
  const auto near_chord = std::count_if(wall.begin(), wall.end(), [&](const Eigen::Vector2d& q) {
    return std::abs(q.x()) >= cos_chord * q.norm();
  });
  if (2 * near_chord < options.min_points) return std::nullopt;
  const std::optional<Circle2d> circle = FitCircleAlgebraic(wall);
  if (!circle || std::abs(circle->radius - radius) > options.max_radius_error) return std::nullopt;
  const Eigen::Vector2d& centre = circle->centre;
  // Along the jaw (y_G) the two blades touching opposite walls already centre the grasp; the
  // circle only says how far along the chord (x_G) the axis lies.
  return X_CG * Eigen::Vector3d(centre.x(), 0.0, 0.0);
}

std::optional<BoreRim> RimCentre(const ScenePyramid& scene, const Eigen::Isometry3d& X_CG,
                                 double radius, double z_top_G, const RimCentreOptions& options) {
  if (!(radius > 0.0) || options.sectors < 3 || scene.num_levels() == 0) return std::nullopt;
  const SceneLevel& level = scene.level(0);
  const double outer = radius + options.outer_band;
  // Face points are gathered out to `disc` from the grasp's axis; the ball reaches that at any
  // height up to the palm side of the grasp.
  const double disc = outer + options.search;
  const double reach = std::hypot(disc, std::max(std::abs(z_top_G), disc) + disc);
  const std::vector<Neighbor> near = level.index.WithinRadius(X_CG.translation(), reach);
  // The ring's top-face points in frame F (origin the grasp's, z_F `axis_C`), as (index, p_F).
  auto ring = [&](const Eigen::Vector3d& axis_C) {
    Eigen::Isometry3d X_CF = X_CG;
    X_CF.linear() =
        Eigen::Quaterniond::FromTwoVectors(X_CG.linear().col(2), axis_C).toRotationMatrix() *
        X_CG.linear();
    const Eigen::Isometry3d X_FC = X_CF.inverse();
    std::vector<std::pair<Eigen::Index, Eigen::Vector3d>> found;
    for (const Neighbor& n : near) {
      const Eigen::Vector3d p_F = X_FC * level.points.col(n.index);
      if (p_F.z() > z_top_G) continue;
      const double rho = p_F.head<2>().norm();
      if (rho > disc) continue;
      // The top face looks back along the approach (toward the camera): normal along -z_F.
      if (-axis_C.dot(level.normals.col(n.index)) < options.min_normal_z) continue;
      found.emplace_back(n.index, p_F);
    }
    return std::make_pair(X_CF, found);
  };
  // The bore's axis: against the top face's mean normal, found about the grasp's approach.
  Eigen::Vector3d up_C = Eigen::Vector3d::Zero();
  for (const auto& [index, p_F] : ring(X_CG.linear().col(2)).second)
    up_C += level.normals.col(index);
  if (!(up_C.norm() > 0.0)) return std::nullopt;
  const Eigen::Vector3d axis_C = -up_C.normalized();
  // About that axis: the top face's points in the plane across it, and the sectors they fill.
  const auto [X_CF, points] = ring(axis_C);
  std::vector<Eigen::Vector2d> face;
  std::vector<bool> filled(static_cast<size_t>(options.sectors), false);
  double height_F = 0.0;
  for (const auto& [index, p_F] : points) {
    face.push_back(p_F.head<2>());
    height_F += p_F.z();
    const double angle = std::atan2(p_F.y(), p_F.x()) + std::numbers::pi;
    filled[static_cast<size_t>(
        std::min(options.sectors - 1,
                 static_cast<int>(angle / (2.0 * std::numbers::pi) * options.sectors)))] = true;
  }
  const auto sectors = std::count(filled.begin(), filled.end(), true);
  if (face.empty() ||
      static_cast<double>(sectors) < options.min_sector_fraction * options.sectors) {
    return std::nullopt;
  }
  height_F /= static_cast<double>(face.size());
  // The rim is the largest circle about which no top-face point lies, within search of the
  // grasp's axis and inside the disc the points were gathered from. The clearance has a local
  // maximum in every gap between face points: a grid over the search, then finer grids about
  // each of its best few centres.
  auto clearance = [&](const Eigen::Vector2d& c) {
    double nearest = std::pow(disc - c.norm(), 2);
    for (const Eigen::Vector2d& q : face) nearest = std::min(nearest, (q - c).squaredNorm());
    return std::sqrt(nearest);
  };
  // The best centre on a grid of `step` within `half` of `around`, and its clearance.
  auto grid = [&](const Eigen::Vector2d& around, double half, double step,
                  std::vector<std::pair<double, Eigen::Vector2d>>* all) {
    std::pair<double, Eigen::Vector2d> best(-1.0, around);
    const int n = static_cast<int>(std::round(half / step));
    for (int i = -n; i <= n; ++i) {
      for (int j = -n; j <= n; ++j) {
        const Eigen::Vector2d c = around + step * Eigen::Vector2d(i, j);
        if (c.norm() > options.search) continue;
        const double d = clearance(c);
        if (all) all->emplace_back(d, c);
        if (d > best.first) best = {d, c};
      }
    }
    return best;
  };
  std::vector<std::pair<double, Eigen::Vector2d>> coarse;
  grid(Eigen::Vector2d::Zero(), options.search, options.grid, &coarse);
  const size_t starts = std::min<size_t>(coarse.size(), static_cast<size_t>(options.grid_starts));
  std::partial_sort(coarse.begin(), coarse.begin() + static_cast<std::ptrdiff_t>(starts),
                    coarse.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  double best = -1.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < starts; ++k) {
    std::pair<double, Eigen::Vector2d> fine = coarse[k];
    for (const double step : {0.2 * options.grid, 0.04 * options.grid}) {
      fine = grid(fine.second, 5.0 * step, step, nullptr);
    }
    if (fine.first > best) std::tie(best, centre) = fine;
  }
  // A centre at the end of the search is not the bore's: the fit stands beside it.
  if (centre.norm() > 0.9 * options.search) return std::nullopt;
  if (best < radius - options.max_radius_shortfall || best > outer) return std::nullopt;
  Eigen::Isometry3d X_CG_rim = X_CF;
  X_CG_rim.translation() = X_CF * Eigen::Vector3d(centre.x(), centre.y(), 0.0);
  return BoreRim{X_CF * Eigen::Vector3d(centre.x(), centre.y(), height_F), axis_C, X_CG_rim, best,
                 static_cast<int>(sectors)};
}

}  // namespace fitgrasp
