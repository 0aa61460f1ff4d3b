#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace fitgrasp {

/// A circle in a plane: centre and radius in the points' units.
struct Circle2d {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

/// Kåsa's algebraic circle fit: x² + y² + D x + E y + F = 0 in least squares over `points`.
/// nullopt with fewer than 3 points or when the fit has no real radius (collinear points). Biased
/// toward small radii on a short, noisy arc; refine geometrically where that matters.
std::optional<Circle2d> FitCircleAlgebraic(const std::vector<Eigen::Vector2d>& points);

}  // namespace fitgrasp
