#include "core/fitting/ipfo.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace fitgrasp {
namespace {

// E for finger samples (p, n_f) against fixed pairs (q, n_q); one fused pass.
double Error(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& n_f, const Eigen::Matrix3Xd& q,
             const Eigen::Matrix3Xd& n_q, double alpha, double* point_to_plane) {
  double e_plane = 0.0;
  double e_normal = 0.0;
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    const double h = (p.col(i) - q.col(i)).dot(n_q.col(i));
    const double f = 1.0 + n_f.col(i).dot(n_q.col(i));
    e_plane += h * h;
    e_normal += f * f;
  }
  if (point_to_plane != nullptr) *point_to_plane = e_plane;
  return e_plane + alpha * alpha * e_normal;
}

// Normal equations of the linearised palm problem about `centroid`: rows
// [(p−c)×n_q, n_q | (q−p)·n_q] (point-to-plane) and [α n̂×n_q, 0 | −α(1 + n̂·n_q)] (normals).
void PalmNormalEquations(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& n_f,
                         const Eigen::Matrix3Xd& q, const Eigen::Matrix3Xd& n_q, double alpha,
                         const Eigen::Vector3d& centroid, Eigen::Matrix<double, 6, 6>* H,
                         Eigen::Matrix<double, 6, 1>* g) {
  H->setZero();
  g->setZero();
  Eigen::Matrix<double, 6, 1> a;
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    const Eigen::Vector3d nq = n_q.col(i);
    a.head<3>() = (p.col(i) - centroid).cross(nq);
    a.tail<3>() = nq;
    const double b = (q.col(i) - p.col(i)).dot(nq);
    H->noalias() += a * a.transpose();
    g->noalias() += a * b;
    const Eigen::Vector3d an = alpha * n_f.col(i).cross(nq);
    const double bn = -alpha * (1.0 + n_f.col(i).dot(nq));
    H->topLeftCorner<3, 3>().noalias() += an * an.transpose();
    g->head<3>().noalias() += an * bn;
  }
}

}  // namespace

void PalmNormalEquations(const Correspondences& c, double alpha, const Eigen::Vector3d& centroid,
                         Eigen::Matrix<double, 6, 6>* H, Eigen::Matrix<double, 6, 1>* g) {
  PalmNormalEquations(c.p, c.n_f, c.q, c.n_q, alpha, centroid, H, g);
}

double FittingError(const Correspondences& c, double alpha, double* point_to_plane) {
  return Error(c.p, c.n_f, c.q, c.n_q, alpha, point_to_plane);
}

IpfoResult SolveIpfo(const Correspondences& c, const Eigen::Vector3d& jaw_axis_C, double width,
                     double min_width, double max_width, const IpfoOptions& options) {
  IpfoResult result;
  const Eigen::Index n = c.size();
  if (n == 0) return result;
  const double alpha = options.alpha;
  Eigen::Matrix3Xd p = c.p;  // Finger samples, moved as we go.
  Eigen::Matrix3Xd n_f = c.n_f;
  Eigen::Matrix3Xd p_try(3, n), n_try(3, n);
  Eigen::Vector3d jaw = jaw_axis_C;
  double d = width;
  double current_error = Error(p, n_f, c.q, c.n_q, alpha, &result.point_to_plane_error);
  result.error = current_error;
  double lm = options.levenberg_marquardt ? options.initial_lm_lambda : 0.0;
  Eigen::Matrix<double, 6, 6> H;
  Eigen::Matrix<double, 6, 1> g;
  for (int round = 0; round < std::max(1, options.max_rounds); ++round) {
    const double previous_error = current_error;
    // Palm step: x = (r, t), rotation about the pairs' centroid (conditioning).
    const Eigen::Vector3d centroid = p.rowwise().mean();
    PalmNormalEquations(p, n_f, c.q, c.n_q, alpha, centroid, &H, &g);
    H.diagonal().array() += options.damping * (H.trace() / 6.0) + 1e-18;
    // Levenberg–Marquardt: the normal term (1 + n̂·n_q)² is non-negative and quadratic in the
    // angle, so its Gauss–Newton model can overshoot; a step that raises E is retried with
    // more damping, so every accepted palm step descends.
    for (int attempt = 0; attempt < 8; ++attempt) {
      // Isotropic per block (rotation, translation) so the damping is frame-invariant.
      Eigen::Matrix<double, 6, 6> H_lm = H;
      H_lm.diagonal().head<3>().array() += lm * H.topLeftCorner<3, 3>().trace() / 3.0;
      H_lm.diagonal().tail<3>().array() += lm * H.bottomRightCorner<3, 3>().trace() / 3.0;
      const Eigen::Matrix<double, 6, 1> x = H_lm.ldlt().solve(g);
      const Eigen::Vector3d r = x.head<3>();
      const double angle = r.norm();
      const Eigen::Matrix3d R = angle > 0.0 ? Eigen::AngleAxisd(angle, r / angle).toRotationMatrix()
                                            : Eigen::Matrix3d::Identity();
      const Eigen::Vector3d t = centroid + x.tail<3>() - R * centroid;
      p_try.noalias() = R * p;
      p_try.colwise() += t;
      n_try.noalias() = R * n_f;
      const double trial_error = Error(p_try, n_try, c.q, c.n_q, alpha, nullptr);
      if (!options.levenberg_marquardt || trial_error <= current_error) {
        p.swap(p_try);
        n_f.swap(n_try);
        jaw = R * jaw;
        Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
        step.linear() = R;
        step.translation() = t;
        result.delta_X = step * result.delta_X;
        current_error = trial_error;
        lm = std::max(options.initial_lm_lambda, 0.1 * lm);
        break;
      }
      lm = std::max(10.0 * lm, 1e-3);
    }

    // Finger step: closed-form δd along each finger's side of the (rotated) jaw axis:
    // H_i = (p̂_i − q_i)·n_q,i, K_i = −(s_i/2)(R v0)·n_q,i, δd = ΣKH / ΣK², clamped.
    if (options.optimize_width) {
      double kh = 0.0;
      double kk = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double h = (p.col(i) - c.q.col(i)).dot(c.n_q.col(i));
        const double k = -0.5 * c.side[i] * jaw.dot(c.n_q.col(i));
        kh += k * h;
        kk += k * k;
      }
      if (kk >= 1e-12) {
        const double dd = std::clamp(kh / kk, min_width - d, max_width - d);
        for (Eigen::Index i = 0; i < n; ++i) p.col(i) += (0.5 * c.side[i] * dd) * jaw;
        d += dd;
      }
    }
    current_error = Error(p, n_f, c.q, c.n_q, alpha, &result.point_to_plane_error);
    result.error = current_error;
    result.rounds = round + 1;
    if (std::abs(previous_error - current_error) <= options.relative_tolerance * current_error ||
        current_error < 1e-20) {
      break;
    }
  }
  result.delta_width = d - width;
  return result;
}

}  // namespace fitgrasp
