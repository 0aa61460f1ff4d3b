#include "core/evaluation/force_closure.h"

#include <stdio.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include <Eigen/Eigenvalues>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace fitgrasp {
namespace {

// A unit vector orthogonal to n.
Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(helper).normalized();
}

// Runs qhull on the wrenches (6xN) and returns the smallest distance from the origin to a facet
// hyperplane, negative when the origin is outside some facet. A set qhull finds flat (its
// initial simplex has no volume) has an empty interior, so its margin is 0: no ball around the
// origin fits. `options` are qhull's ("Pp" silences precision warnings, "QJ" joggles).
absl::StatusOr<double> HullMargin(const Eigen::Matrix<double, 6, Eigen::Dynamic>& wrenches,
                                  const char* options) {
  std::vector<coordT> points(wrenches.data(), wrenches.data() + wrenches.size());
  char* message = nullptr;
  size_t message_size = 0;
  FILE* errors = open_memstream(&message, &message_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors);
  std::string command_text = std::string("qhull ") + options;
  std::vector<char> command(command_text.begin(), command_text.end());
  command.push_back('\0');
  const int exit_code =
      qh_new_qhull(qh, 6, static_cast<int>(wrenches.cols()), points.data(),
                   /*ismalloc=*/False, command.data(), /*outfile=*/nullptr, errors);
  double margin = std::numeric_limits<double>::infinity();
  if (exit_code == 0) {
    for (facetT* facet = qh->facet_list; facet != nullptr && facet->next != nullptr;
         facet = facet->next) {
      // Facet hyperplane: normal·x + offset = 0, interior on the negative side, so the origin's
      // signed distance is `offset`: inside means offset < 0 for every facet.
      margin = std::min(margin, -facet->offset);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0;
  int total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  fclose(errors);
  std::string text = message != nullptr ? std::string(message, message_size) : std::string();
  free(message);  // NOLINT(cppcoreguidelines-no-malloc): allocated by open_memstream.
  if (exit_code == qh_ERRsingular) return 0.0;
  if (exit_code != 0) {
    return absl::InternalError(absl::StrCat("qhull failed (code ", exit_code, ") on ",
                                            wrenches.cols(), " wrenches: ", text.substr(0, 300)));
  }
  return margin;
}

}  // namespace

absl::Status Validate(const ForceClosureOptions& options) {
  if (!(options.friction_coefficient >= 0.0) || !std::isfinite(options.friction_coefficient)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "friction_coefficient must be finite and >= 0, got ", options.friction_coefficient));
  }
  if (options.cone_edges < 3 || options.cone_edges > 64) {
    return absl::InvalidArgumentError(
        absl::StrCat("cone_edges must be in [3, 64], got ", options.cone_edges));
  }
  if (!(options.min_epsilon >= 0.0) || !std::isfinite(options.min_epsilon)) {
    return absl::InvalidArgumentError(
        absl::StrCat("min_epsilon must be finite and >= 0, got ", options.min_epsilon));
  }
  return absl::OkStatus();
}

absl::StatusOr<ForceClosureResult> EvaluateForceClosure(const Eigen::Matrix3Xd& p_WC,
                                                        const Eigen::Matrix3Xd& n_W,
                                                        const Eigen::Vector3d& p_Wo,
                                                        double torque_length,
                                                        const ForceClosureOptions& options) {
  if (absl::Status valid = Validate(options); !valid.ok()) return valid;
  if (p_WC.cols() != n_W.cols()) {
    return absl::InvalidArgumentError(
        absl::StrCat("got ", p_WC.cols(), " contact points but ", n_W.cols(), " normals"));
  }
  if (!p_WC.allFinite() || !n_W.allFinite() || !p_Wo.allFinite()) {
    return absl::InvalidArgumentError("non-finite contact point, normal or centre of mass");
  }
  if (!(torque_length > 0.0) || !std::isfinite(torque_length)) {
    return absl::InvalidArgumentError(
        absl::StrCat("torque_length must be finite and > 0, got ", torque_length));
  }
  const int m = options.cone_edges;
  const double mu = options.friction_coefficient;
  ForceClosureResult result;
  result.num_wrenches = static_cast<int>(p_WC.cols()) * m;
  Eigen::Matrix<double, 6, Eigen::Dynamic> wrenches(6, result.num_wrenches);
  for (int c = 0; c < p_WC.cols(); ++c) {
    const Eigen::Vector3d n = n_W.col(c).normalized();
    const Eigen::Vector3d t1 = AnyPerpendicular(n);
    const Eigen::Vector3d t2 = n.cross(t1);
    const Eigen::Vector3d r = p_WC.col(c) - p_Wo;
    for (int k = 0; k < m; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / m;
      const Eigen::Vector3d f = -n + mu * (std::cos(angle) * t1 + std::sin(angle) * t2);
      wrenches.col(c * m + k) << f, r.cross(f) / torque_length;
    }
  }
  if (result.num_wrenches < 7) return result;  // A 6-D hull needs 7 points around the origin.
  // Rank from the eigenvalues of W·Wᵀ (the squared singular values of W).
  const Eigen::Matrix<double, 6, 6> gram = wrenches * wrenches.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(gram);
  const Eigen::Matrix<double, 6, 1>& lambda = eigen.eigenvalues();
  result.rank = static_cast<int>((lambda.array() > 1e-18 * lambda.maxCoeff()).count());
  if (result.rank < 6) return result;  // Flat wrench set: some wrench cannot be resisted.
  absl::StatusOr<double> margin = HullMargin(wrenches, "Pp");
  if (!margin.ok()) margin = HullMargin(wrenches, "Pp QJ");  // Precision trouble: joggle.
  if (!margin.ok()) return margin.status();
  result.epsilon = std::max(0.0, *margin);
  result.force_closure = *margin > options.min_epsilon;
  return result;
}

}  // namespace fitgrasp
