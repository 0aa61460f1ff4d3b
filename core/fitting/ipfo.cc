#include "core/fitting/ipfo.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace fitgrasp {
namespace {

// Column-wise cross products of two 3xN matrices.
Eigen::Matrix3Xd CrossColumns(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  Eigen::Matrix3Xd c(3, a.cols());
  c.row(0) = a.row(1).cwiseProduct(b.row(2)) - a.row(2).cwiseProduct(b.row(1));
  c.row(1) = a.row(2).cwiseProduct(b.row(0)) - a.row(0).cwiseProduct(b.row(2));
  c.row(2) = a.row(0).cwiseProduct(b.row(1)) - a.row(1).cwiseProduct(b.row(0));
  return c;
}

double Error(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& n_f, const Eigen::Matrix3Xd& q,
             const Eigen::Matrix3Xd& n_q, double alpha, double* point_to_plane) {
  const Eigen::RowVectorXd plane = (p - q).cwiseProduct(n_q).colwise().sum();
  const Eigen::RowVectorXd facing = (n_f.cwiseProduct(n_q).colwise().sum().array() + 1.0).matrix();
  const double e_plane = plane.squaredNorm();
  if (point_to_plane != nullptr) *point_to_plane = e_plane;
  return e_plane + alpha * alpha * facing.squaredNorm();
}

}  // namespace

double FittingError(const Correspondences& c, double alpha, double* point_to_plane) {
  return Error(c.p, c.n_f, c.q, c.n_q, alpha, point_to_plane);
}

IpfoResult SolveIpfo(const Correspondences& c, const Eigen::Vector3d& jaw_axis_C, double width,
                     double min_width, double max_width, const IpfoOptions& options) {
  IpfoResult result;
  const int n = c.size();
  if (n == 0) return result;
  const double alpha = options.alpha;
  Eigen::Matrix3Xd p = c.p;  // Finger samples, moved as we go.
  Eigen::Matrix3Xd n_f = c.n_f;
  Eigen::Vector3d jaw = jaw_axis_C;
  double d = width;
  // Rows of the linearised palm problem: point-to-plane [(p−c)×n_q, n_q] and normal
  // opposition [α n̂×n_q, 0] (only rotation), stacked as A (n×6) and B (n×3).
  Eigen::Matrix<double, Eigen::Dynamic, 6> A(n, 6);
  Eigen::Matrix<double, Eigen::Dynamic, 3> B(n, 3);
  double current_error = Error(p, n_f, c.q, c.n_q, alpha, nullptr);
  double lm = options.levenberg_marquardt ? options.initial_lm_lambda : 0.0;
  double previous_error = std::numeric_limits<double>::infinity();
  for (int round = 0; round < std::max(1, options.max_rounds); ++round) {
    // Palm step: x = (r, t), rotation about the pairs' centroid.
    const Eigen::Vector3d centroid = p.rowwise().mean();
    A.leftCols<3>() = CrossColumns(p.colwise() - centroid, c.n_q).transpose();
    A.rightCols<3>() = c.n_q.transpose();
    const Eigen::VectorXd b = (c.q - p).cwiseProduct(c.n_q).colwise().sum().transpose();
    B = alpha * CrossColumns(n_f, c.n_q).transpose();
    const Eigen::VectorXd bn =
        -alpha * (n_f.cwiseProduct(c.n_q).colwise().sum().array() + 1.0).matrix().transpose();
    Eigen::Matrix<double, 6, 6> H = A.transpose() * A;
    H.topLeftCorner<3, 3>() += B.transpose() * B;
    Eigen::Matrix<double, 6, 1> g = A.transpose() * b;
    g.head<3>() += B.transpose() * bn;
    H.diagonal().array() += options.damping * (H.trace() / 6.0) + 1e-18;
    // Levenberg–Marquardt: the normal term (1 + n̂·n_q)² is non-negative and quadratic in the
    // angle, so its Gauss–Newton model can overshoot; a step that raises E is retried with
    // more (Marquardt-scaled) damping, which makes every accepted palm step a descent step.
    Eigen::Matrix3Xd p_try, n_try;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    double trial_error = current_error;
    bool accepted = false;
    for (int attempt = 0; attempt < 8; ++attempt) {
      Eigen::Matrix<double, 6, 6> H_lm = H;
      H_lm.diagonal() += lm * H.diagonal();
      const Eigen::Matrix<double, 6, 1> x = H_lm.ldlt().solve(g);
      const Eigen::Vector3d r = x.head<3>();
      const double angle = r.norm();
      R = angle > 0.0 ? Eigen::AngleAxisd(angle, r / angle).toRotationMatrix()
                      : Eigen::Matrix3d::Identity();
      step.linear() = R;
      step.translation() = centroid + x.tail<3>() - R * centroid;
      p_try = (R * p).colwise() + step.translation();
      n_try = R * n_f;
      trial_error = Error(p_try, n_try, c.q, c.n_q, alpha, nullptr);
      if (!options.levenberg_marquardt || trial_error <= current_error) {
        accepted = true;
        lm = std::max(options.initial_lm_lambda, 0.1 * lm);
        break;
      }
      lm = std::max(10.0 * lm, 1e-3);
    }
    if (accepted) {
      p = std::move(p_try);
      n_f = std::move(n_try);
      jaw = R * jaw;
      result.delta_X = step * result.delta_X;
      current_error = trial_error;
    }

    // Finger step: closed-form δd along each finger's side of the (rotated) jaw axis:
    // H_i = (p̂_i − q_i)·n_q,i, K_i = −(s_i/2)(R v0)·n_q,i, δd = ΣKH / ΣK², clamped.
    if (options.optimize_width) {
      const Eigen::RowVectorXd h = (p - c.q).cwiseProduct(c.n_q).colwise().sum();
      const Eigen::RowVectorXd k =
          (-0.5 * c.side.transpose().array() * (jaw.transpose() * c.n_q).array()).matrix();
      const double kk = k.squaredNorm();
      if (kk >= 1e-12) {
        const double dd = std::clamp(k.dot(h) / kk, min_width - d, max_width - d);
        p.noalias() += jaw * ((0.5 * dd) * c.side.transpose());
        d += dd;
      }
    }
    result.error = Error(p, n_f, c.q, c.n_q, alpha, &result.point_to_plane_error);
    current_error = result.error;
    result.rounds = round + 1;
    if (std::abs(previous_error - result.error) <= options.relative_tolerance * result.error ||
        result.error < 1e-20) {
      break;
    }
    previous_error = result.error;
  }
  result.delta_width = d - width;
  return result;
}

}  // namespace fitgrasp
