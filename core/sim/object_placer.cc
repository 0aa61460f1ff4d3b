#include "core/sim/object_placer.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "absl/strings/str_cat.h"

#include "core/sim/bin_model.h"
#include "core/sim/object_model.h"

namespace fitgrasp {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Probe steps (metres), tried largest first when conservative advancement alone would crawl
// (a part sliding past a neighbour's side). Two bodies can only pass through each other in one
// step longer than their two thicknesses together; the thinnest library part is 2 mm thick, so
// 3 mm probes cannot tunnel.
constexpr double kProbeSteps[] = {3e-3, 1.5e-3, 7.5e-4, 3.75e-4, 1.875e-4};
// Conservative steps shorter than this count as crawling: probes take over.
constexpr double kCrawlStep = 1e-3;
// FCL may return up to (1 + e) times the true distance when it prunes bounding-volume pairs with
// relative error e; dividing by (1 + e) gives a guaranteed lower bound, which keeps every step
// conservative while the queries get cheaper.
constexpr double kDistanceRelativeError = 0.25;

struct Body {
  Eigen::Matrix3Xd vertices;  // O.
  Eigen::Vector3d com_O;
  double radius = 0.0;  // Largest vertex distance from the centre of mass.
  std::shared_ptr<Bvh> bvh;
};

Body MakeBody(const TriangleMesh& mesh) {
  Body body;
  body.vertices = mesh.vertices;
  body.com_O = MeshCentroid(mesh);
  body.radius = (mesh.vertices.colwise() - body.com_O).colwise().norm().maxCoeff();
  std::vector<fcl::Vector3d> v(mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i) v[i] = mesh.vertices.col(i);
  std::vector<fcl::Triangle> t;
  t.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& tri : mesh.triangles) t.emplace_back(tri[0], tri[1], tri[2]);
  body.bvh = std::make_shared<Bvh>();
  body.bvh->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  body.bvh->addSubModel(v, t);
  body.bvh->endModel();
  return body;
}

Eigen::Quaterniond RandomRotation(std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(*rng), normal(*rng), normal(*rng), normal(*rng));
  return q.normalized();
}

// The world "up" direction u in O that the part comes to rest with on a flat floor: quasi-static
// tipping from a random orientation, i.e. descent of the centre of mass height above the lowest
// vertex, h(u) = u·c − min_i u·v_i, over the unit sphere.
Eigen::Vector3d RestingUp(const Body& body, std::mt19937_64* rng) {
  auto height = [&body](const Eigen::Vector3d& u) {
    return u.dot(body.com_O) - (u.transpose() * body.vertices).minCoeff();
  };
  std::normal_distribution<double> normal;
  Eigen::Vector3d u = RandomRotation(rng).toRotationMatrix().col(2);
  double h = height(u);
  double sigma = 0.35;
  for (int i = 0; i < 240; ++i, sigma *= 0.985) {
    const Eigen::Vector3d step(normal(*rng), normal(*rng), normal(*rng));
    const Eigen::Vector3d candidate = (u + sigma * step).normalized();
    const double hc = height(candidate);
    if (hc < h) {
      u = candidate;
      h = hc;
    }
  }
  return u;
}

struct DistanceData {
  fcl::DistanceRequestd request;
  double min_distance = kInf;
  int queries = 0;
};

bool DistanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                      double& dist) {
  auto* d = static_cast<DistanceData*>(data);
  dist = d->min_distance;
  // Bounding boxes farther apart than the best distance so far cannot improve it.
  if (o1->getAABB().distance(o2->getAABB()) >= d->min_distance) return false;
  fcl::DistanceResultd result;
  fcl::distance(o1, o2, d->request, result);
  ++d->queries;
  d->min_distance = std::min(d->min_distance, result.min_distance);
  dist = d->min_distance;
  return dist <= 0.0;
}

class Placer {
 public:
  Placer(const BinDescription& bin, const PlacementOptions& options)
      : options_(options),
        half_x_(0.5 * bin.inner_size.x() - options.wall_margin),
        half_y_(0.5 * bin.inner_size.y() - options.wall_margin),
        rim_(bin.wall_height),
        rng_(options.seed) {
    manager_.setup();
  }

  // Drops `body` and returns its resting pose X_BO; `what` names the part in errors.
  absl::StatusOr<Eigen::Isometry3d> Place(const Body& body, const std::string& what) {
    bool fits_somewhere = false;
    for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
      std::optional<Eigen::Isometry3d> start = StartPose(body);
      if (!start) continue;
      fits_somewhere = true;
      Eigen::Isometry3d X = *start;
      if (!Descend(body, &X)) continue;
      // Landed on the floor in its resting orientation: its support face lies flat, it is at
      // rest already. Anything else (on other parts, tilted) settles.
      if (FloorGap(body, X) >= 2.0 * options_.contact_gap) Settle(body, &X);
      if ((X * body.com_O).z() > rim_) continue;  // Would rest above the rim: try elsewhere.
      Add(body, X);
      return X;
    }
    if (!fits_somewhere) {
      return absl::InvalidArgumentError(absl::StrCat(
          what, " does not fit the bin: its resting footprint is larger than the inner floor ",
          2 * half_x_, " x ", 2 * half_y_, " m in every orientation tried"));
    }
    return absl::InvalidArgumentError(absl::StrCat(
        "bin too small: ", what, " found no resting place below the rim (wall height ", rim_,
        " m) after ", options_.max_attempts, " drops, with ", placed_.size(), " parts already in"));
  }

  int queries() const { return queries_; }

 private:
  // A resting orientation with a random yaw at a random spot inside the walls, above the pile.
  std::optional<Eigen::Isometry3d> StartPose(const Body& body) {
    const Eigen::Vector3d up = RestingUp(body, &rng_);
    const Eigen::Quaterniond tip = Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ());
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int yaw_try = 0; yaw_try < 24; ++yaw_try) {
      const double yaw = 2.0 * std::numbers::pi * unit(rng_);
      const Eigen::Matrix3d R =
          (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * tip).toRotationMatrix();
      const Eigen::Matrix3Xd v = R * body.vertices;
      const Eigen::Vector3d lo = v.rowwise().minCoeff(), hi = v.rowwise().maxCoeff();
      const double x0 = -half_x_ - lo.x(), x1 = half_x_ - hi.x();
      const double y0 = -half_y_ - lo.y(), y1 = half_y_ - hi.y();
      if (x1 < x0 || y1 < y0) continue;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = R;
      X.translation() = Eigen::Vector3d(x0 + (x1 - x0) * unit(rng_), y0 + (y1 - y0) * unit(rng_),
                                        pile_top_ + 0.005 - lo.z());
      return X;
    }
    return std::nullopt;
  }

  double FloorGap(const Body& body, const Eigen::Isometry3d& X) const {
    return (X.linear().row(2) * body.vertices).minCoeff() + X.translation().z();
  }

  bool InsideWalls(const Body& body, const Eigen::Isometry3d& X) const {
    const Eigen::Matrix<double, 2, Eigen::Dynamic> xy =
        (X.linear().topRows<2>() * body.vertices).colwise() + X.translation().head<2>();
    return xy.row(0).cwiseAbs().maxCoeff() <= half_x_ && xy.row(1).cwiseAbs().maxCoeff() <= half_y_;
  }

  // A lower bound on the distance from `body` at X to the nearest placed part (inf when none);
  // <= 0 in collision.
  // Distances beyond `cap` are reported as `cap` (no need to know them exactly).
  double PartGap(const Body& body, const Eigen::Isometry3d& X, double cap) {
    if (placed_.empty()) return cap;
    fcl::CollisionObjectd probe(body.bvh, X);
    probe.computeAABB();
    DistanceData data;
    data.min_distance = cap * (1.0 + kDistanceRelativeError);
    data.request.rel_err = kDistanceRelativeError;
    manager_.distance(&probe, &data, DistanceCallback);
    queries_ += data.queries;
    return data.min_distance / (1.0 + kDistanceRelativeError);
  }

  double Gap(const Body& body, const Eigen::Isometry3d& X) {
    const double floor = FloorGap(body, X);
    if (floor < options_.contact_gap) return floor;
    return std::min(floor, PartGap(body, X, floor));
  }

  // Lowers X straight down until the part rests `contact_gap` above something. Returns false when
  // the start pose is already in contact (nothing is moved then).
  bool Descend(const Body& body, Eigen::Isometry3d* X) {
    const double g = options_.contact_gap;
    double gap = Gap(body, *X);
    if (gap < g) return false;
    for (int i = 0; i < 400; ++i) {
      // Conservative advancement: no point of the part moves farther than the gap.
      if (gap - g >= kCrawlStep) {
        X->translation().z() -= gap - g;
        gap = Gap(body, *X);
        continue;
      }
      const double floor = FloorGap(body, *X);
      if (floor < 2.0 * g) return true;  // Resting on the floor.
      if (gap - g >= kProbeSteps[std::size(kProbeSteps) - 1]) {
        X->translation().z() -= gap - g;  // Close the last bit conservatively.
        gap = Gap(body, *X);
      }
      // Touching a part, but maybe only at its side: probe straight down.
      bool moved = false;
      for (const double step : kProbeSteps) {
        if (step > floor - g) continue;
        Eigen::Isometry3d lower = *X;
        lower.translation().z() -= step;
        const double lower_gap = Gap(body, lower);
        if (lower_gap >= g) {
          *X = lower;
          gap = lower_gap;
          moved = true;
          break;
        }
      }
      if (!moved) return true;
    }
    return true;
  }

  // Quasi-static settling: random small tilts/turns about the centre of mass and shifts, each
  // followed by a fresh drop, kept when the centre of mass ends lower.
  void Settle(const Body& body, Eigen::Isometry3d* X) {
    std::normal_distribution<double> normal;
    double angle_sigma = options_.settle_angle, shift_sigma = options_.settle_shift;
    double com_z = (*X * body.com_O).z();
    int rejected = 0, shrinks = 0;
    for (int i = 0; i < options_.settle_iterations; ++i) {
      const Eigen::Vector3d axis =
          Eigen::Vector3d(normal(rng_), normal(rng_), 0.5 * normal(rng_)).normalized();
      const double angle = angle_sigma * normal(rng_);
      const Eigen::Vector3d shift(shift_sigma * normal(rng_), shift_sigma * normal(rng_), 0.0);
      const Eigen::Vector3d com_B = *X * body.com_O;
      Eigen::Isometry3d candidate = Eigen::Isometry3d::Identity();
      candidate.translate(com_B + shift).rotate(Eigen::AngleAxisd(angle, axis)).translate(-com_B);
      candidate = candidate * *X;
      candidate.translation().z() +=
          std::abs(angle) * body.radius + shift.norm() + 2.0 * options_.contact_gap;
      bool accepted = false;
      if (InsideWalls(body, candidate) && Descend(body, &candidate)) {
        const double candidate_z = (candidate * body.com_O).z();
        if (candidate_z < com_z - 1e-5) {
          *X = candidate;
          com_z = candidate_z;
          accepted = true;
        }
      }
      rejected = accepted ? 0 : rejected + 1;
      shrinks = accepted ? 0 : shrinks;
      if (rejected >= 5) {
        if (++shrinks > 2) break;  // Nothing lowers it even with small steps: at rest.
        angle_sigma *= 0.5;
        shift_sigma *= 0.5;
        rejected = 0;
      }
    }
  }

  void Add(const Body& body, const Eigen::Isometry3d& X) {
    placed_.push_back(std::make_unique<fcl::CollisionObjectd>(body.bvh, X));
    placed_.back()->computeAABB();
    manager_.registerObject(placed_.back().get());
    manager_.update();
    const double top = (X.linear().row(2) * body.vertices).maxCoeff() + X.translation().z();
    pile_top_ = std::max(pile_top_, top);
  }

  PlacementOptions options_;
  double half_x_, half_y_, rim_;
  std::mt19937_64 rng_;
  double pile_top_ = 0.0;
  int queries_ = 0;
  fcl::DynamicAABBTreeCollisionManagerd manager_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> placed_;
};

}  // namespace

absl::Status Validate(const PlacementOptions& o) {
  if (!(o.contact_gap > 0.0 && o.contact_gap <= 1e-3)) {
    return absl::InvalidArgumentError(
        absl::StrCat("placement contact_gap = ", o.contact_gap, " m; expected (0, 0.001]"));
  }
  if (o.settle_iterations < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("placement settle_iterations = ", o.settle_iterations, "; expected >= 0"));
  }
  if (!(o.settle_angle > 0.0 && o.settle_angle < 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("placement settle_angle = ", o.settle_angle, " rad; expected (0, 1)"));
  }
  if (!(o.settle_shift >= 0.0 && o.settle_shift < 0.05)) {
    return absl::InvalidArgumentError(
        absl::StrCat("placement settle_shift = ", o.settle_shift, " m; expected [0, 0.05)"));
  }
  if (o.max_attempts < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("placement max_attempts = ", o.max_attempts, "; expected >= 1"));
  }
  if (!(o.wall_margin >= 0.0 && o.wall_margin < 0.01)) {
    return absl::InvalidArgumentError(
        absl::StrCat("placement wall_margin = ", o.wall_margin, " m; expected [0, 0.01)"));
  }
  return absl::OkStatus();
}

absl::StatusOr<PlacementResult> DropAndSettle(const BinDescription& bin,
                                              const std::vector<SimObjectModel>& models,
                                              const std::vector<int>& drop_order,
                                              const PlacementOptions& options) {
  if (absl::Status s = ValidateBin(bin); !s.ok()) return s;
  if (absl::Status s = Validate(options); !s.ok()) return s;
  std::vector<Body> bodies;
  for (size_t m = 0; m < models.size(); ++m) {
    if (models[m].mesh.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("part '", models[m].name, "' (model ", m, ") has an empty mesh"));
    }
    bodies.push_back(MakeBody(models[m].mesh));
  }
  Placer placer(bin, options);
  PlacementResult result;
  for (size_t k = 0; k < drop_order.size(); ++k) {
    const int m = drop_order[k];
    if (m < 0 || m >= static_cast<int>(bodies.size())) {
      return absl::InvalidArgumentError(
          absl::StrCat("drop_order[", k, "] = ", m, " names no model (", bodies.size(), " given)"));
    }
    absl::StatusOr<Eigen::Isometry3d> X_BO =
        placer.Place(bodies[m], absl::StrCat("part '", models[m].name, "' (drop ", k, ")"));
    if (!X_BO.ok()) return X_BO.status();
    result.X_WO.push_back(bin.X_WB * *X_BO);
  }
  result.distance_queries = placer.queries();
  return result;
}

}  // namespace fitgrasp
