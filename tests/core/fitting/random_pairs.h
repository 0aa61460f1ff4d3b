#pragma once

#include <random>

#include <Eigen/Core>

#include "core/fitting/correspondence_matcher.h"

namespace fitgrasp::testing {

/// `n` pairs at random points within ±1 cm with normals in random directions (seeded): nothing
/// is free, neither a rotation nor a translation.
inline Correspondences PairsWithRandomNormals(int n = 200, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  Correspondences c;
  c.p.resize(3, n);
  c.n_q.resize(3, n);
  for (int i = 0; i < n; ++i) {
    c.p.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.n_q.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  }
  c.q = c.p;
  c.n_f = -c.n_q;
  return c;
}

}  // namespace fitgrasp::testing
