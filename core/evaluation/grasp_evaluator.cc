#include "core/evaluation/grasp_evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>

#include "absl/strings/str_cat.h"

#include "core/collision/gripper_collision.h"
#include "core/collision/sweep_schedule.h"
#include "core/common/status_macros.h"
#include "core/evaluation/force_closure.h"
#include "core/geometry/mesh_sampling.h"

namespace fitgrasp {
namespace {

// Widths within this of the gripper's range count as in range (printing round-off).
constexpr double kWidthSlack = 1e-9;
// How deep below an object's surface contact-face samples are looked for (GraspVerdict::
// penetration saturates here).
constexpr double kPenetrationProbe = 0.005;

absl::Status Positive(double value, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    return absl::InvalidArgumentError(absl::StrCat(field, " must be finite and > 0, got ", value));
  }
  return absl::OkStatus();
}

absl::Status NonNegative(double value, const char* field) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    return absl::InvalidArgumentError(absl::StrCat(field, " must be finite and >= 0, got ", value));
  }
  return absl::OkStatus();
}

// A contact-face sample touching an object.
struct Touch {
  int obstacle = -1;
  double signed_distance = 0.0;
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();  // Closest point on the object.
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();   // Object's outward normal there.
};

// One finger's touching samples, and how deep its contact faces sink into any object.
struct FingerTouches {
  std::vector<Touch> touches;
  double penetration = 0.0;
};

// Indices of up to `count` of `points` (3xN) spread out by farthest-point sampling, starting
// from the point farthest from their centroid.
std::vector<int> FarthestPoints(const Eigen::Matrix3Xd& points, int count) {
  const int n = static_cast<int>(points.cols());
  if (n <= count) {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  const Eigen::Vector3d centroid = points.rowwise().mean();
  Eigen::VectorXd distance = (points.colwise() - centroid).colwise().squaredNorm().transpose();
  std::vector<int> chosen;
  int next = 0;
  distance.maxCoeff(&next);
  distance.setConstant(std::numeric_limits<double>::infinity());
  while (static_cast<int>(chosen.size()) < count) {
    chosen.push_back(next);
    const Eigen::VectorXd to_next =
        (points.colwise() - points.col(next)).colwise().squaredNorm().transpose();
    distance = distance.cwiseMin(to_next);
    distance.maxCoeff(&next);
  }
  return chosen;
}

}  // namespace

const char* CollisionPhaseName(CollisionPhase phase) {
  switch (phase) {
    case CollisionPhase::kGrasp:
      return "collision";
    case CollisionPhase::kApproach:
      return "approach_collision";
    case CollisionPhase::kClosing:
      return "closing_collision";
  }
  return "collision";
}

absl::Status Validate(const GraspEvaluationOptions& options) {
  for (const absl::Status& status :
       {Validate(ForceClosureOptions{.friction_coefficient = options.friction_coefficient,
       .cone_edges = options.friction_cone_edges,
       .min_epsilon = options.min_epsilon}),
        NonNegative(options.approach_distance, "approach_distance"),
        NonNegative(options.approach_opening, "approach_opening"),
        Positive(options.sweep_step, "sweep_step"),
        Positive(options.contact_tolerance, "contact_tolerance"),
        NonNegative(options.contact_band, "contact_band"),
        Positive(options.contact_sample_spacing, "contact_sample_spacing")}) {
    if (!status.ok()) return status;
  }
  if (!(options.max_normal_angle > 0.0) || !(options.max_normal_angle <= std::numbers::pi)) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_normal_angle must be in (0, pi] rad, got ", options.max_normal_angle));
  }
  if (options.max_contacts_per_finger < 1) {
    return absl::InvalidArgumentError(absl::StrCat("max_contacts_per_finger must be >= 1, got ",
                                                   options.max_contacts_per_finger));
  }
  return absl::OkStatus();
}

class GraspEvaluator::Impl {
 public:
  Impl(GripperModel gripper_model, GripperCollisionModel collision_model,
       const GraspEvaluationOptions& evaluation_options)
      : gripper(std::move(gripper_model)),
        collision(std::move(collision_model)),
        options(evaluation_options) {}

  GripperModel gripper;
  GripperCollisionModel collision;
  GraspEvaluationOptions options;
  std::array<Eigen::Matrix3Xd, 2> p_GS;  // Dense contact-face samples at the reference width.
  std::array<Eigen::Matrix3Xd, 2> n_GS;  // Their normals, pointing into the grasp.
  std::array<double, 2> area_per_sample = {0.0, 0.0};

  // Every hit of the gripper at (X_WG, width) against every obstacle, sorted by part then
  // obstacle. Only the parts in `mask` are tested.
  std::vector<CollisionHit> Hits(const GroundTruthScene& scene, const Eigen::Isometry3d& X_WG,
                                 double width, unsigned mask, CollisionPhase phase,
                                 double at) const;

  // Fills the contact, fit and force-closure fields of `verdict`.
  absl::Status MeasureContacts(const GroundTruthScene& scene, GraspVerdict* verdict) const;

  // Touching samples of finger `f` at (X_WG, width), one per sample that touches an object.
  FingerTouches Touches(const GroundTruthScene& scene, const Eigen::Isometry3d& X_WG, double width,
                        int f) const;

  // Sweeps back along −z_G at the open width, then closes the jaws; appends the hits of the
  // first colliding pose of each sweep.
  void CheckApproach(const GroundTruthScene& scene, GraspVerdict* verdict) const;
};

std::vector<CollisionHit> GraspEvaluator::Impl::Hits(const GroundTruthScene& scene,
                                                     const Eigen::Isometry3d& X_WG, double width,
                                                     unsigned mask, CollisionPhase phase,
                                                     double at) const {
  std::vector<std::pair<int, int>> found;  // (part, obstacle)
  for (int i = 0; i < scene.num_obstacles(); ++i) {
    const SceneObstacle& obstacle = scene.obstacle(i);
    std::vector<int> parts = collision.CollidingParts(X_WG, width, scene.collision_object(i), mask);
    // FCL sees surfaces crossing; a solid wholly inside the other needs a point test.
    const Eigen::Vector3d p_Wv = obstacle.X_WO * scene.surface(i).mesh().vertices.col(0);
    const std::vector<int> swallowing = collision.PartsContaining(X_WG, width, p_Wv, mask);
    for (int part = 0; part < collision.num_parts(); ++part) {
      if ((MaskOf(collision.parts()[part].kind) & mask) == 0u) continue;
      if (std::find(parts.begin(), parts.end(), part) != parts.end()) continue;
      const auto [min_W, max_W] = collision.PartAabb(part, X_WG, width);
      if (!obstacle.bounds_W.intersects(Eigen::AlignedBox3d(min_W, max_W))) continue;
      const Eigen::Vector3d p_Wpart =
          X_WG * collision.X_GP(part, width) * collision.parts()[part].mesh_P.vertices.col(0);
      const bool swallowed = scene.surface(i).Contains(obstacle.X_WO.inverse() * p_Wpart);
      const bool swallows =
          std::find(swallowing.begin(), swallowing.end(), part) != swallowing.end();
      if (swallowed || swallows) parts.push_back(part);
    }
    for (int part : parts) found.emplace_back(part, i);
  }
  std::sort(found.begin(), found.end());
  std::vector<CollisionHit> hits;
  for (const auto& [part, i] : found) {
    const GripperPart& p = collision.parts()[part];
    hits.push_back({phase, p.name, GripperPartKindName(p.kind), scene.obstacle(i).name, at});
  }
  return hits;
}

void GraspEvaluator::Impl::CheckApproach(const GroundTruthScene& scene,
                                         GraspVerdict* verdict) const {
  // Widths released by the allowance: wider for an external grip, narrower for an internal one.
  const double sign = gripper.release_sign();
  const double allowance = sign * 2.0 * gripper.spec().contact_allowance;
  const double open = verdict->approach_width;
  const SweepSchedule sweep =
      MakeSweepSchedule(options.approach_distance, options.sweep_step, open, verdict->width, sign);
  for (const double s : sweep.approach_offsets) {
    const Eigen::Isometry3d X_WGs = verdict->X_WG * Eigen::Translation3d(0.0, 0.0, -s);
    std::vector<CollisionHit> hits =
        Hits(scene, X_WGs, open + allowance, kAllGripperParts, CollisionPhase::kApproach, s);
    if (!hits.empty()) {
      verdict->hits.insert(verdict->hits.end(), hits.begin(), hits.end());
      verdict->approach_free = false;
      break;
    }
  }
  for (const double w : sweep.closing_widths) {
    std::vector<CollisionHit> hits =
        Hits(scene, verdict->X_WG, w + allowance, kFingerParts, CollisionPhase::kClosing, w);
    if (!hits.empty()) {
      verdict->hits.insert(verdict->hits.end(), hits.begin(), hits.end());
      verdict->approach_free = false;
      break;
    }
  }
}

FingerTouches GraspEvaluator::Impl::Touches(const GroundTruthScene& scene,
                                            const Eigen::Isometry3d& X_WG, double width,
                                            int f) const {
  const Eigen::Isometry3d X_WF = X_WG * gripper.FingerOffset(f, width);
  const Eigen::Matrix3Xd p_WS = X_WF * p_GS[f];
  const Eigen::Matrix3Xd n_WS = X_WF.linear() * n_GS[f];
  Eigen::AlignedBox3d samples_W(p_WS.rowwise().minCoeff(), p_WS.rowwise().maxCoeff());
  const double tolerance = options.contact_tolerance;
  const double probe = std::max(tolerance, kPenetrationProbe);
  samples_W.min().array() -= probe;
  samples_W.max().array() += probe;
  std::vector<int> candidates;
  for (int i = 0; i < scene.num_obstacles(); ++i) {
    if (!scene.obstacle(i).is_bin && scene.obstacle(i).bounds_W.intersects(samples_W)) {
      candidates.push_back(i);
    }
  }
  const double min_cosine = std::cos(options.max_normal_angle);
  FingerTouches result;
  for (int k = 0; k < p_WS.cols(); ++k) {
    Touch best;
    for (int i : candidates) {
      const Eigen::Isometry3d& X_WO = scene.obstacle(i).X_WO;
      const std::optional<SurfacePoint> s =
          scene.surface(i).ClosestWithin(X_WO.inverse() * p_WS.col(k), probe);
      if (!s.has_value()) continue;
      result.penetration = std::max(result.penetration, -s->signed_distance);
      if (std::abs(s->signed_distance) > tolerance) continue;
      const Eigen::Vector3d n_W = X_WO.linear() * s->n_M;
      if (-n_WS.col(k).dot(n_W) < min_cosine) continue;
      if (best.obstacle >= 0 && std::abs(s->signed_distance) >= std::abs(best.signed_distance)) {
        continue;
      }
      best = {i, s->signed_distance, X_WO * s->p_MC, n_W};
    }
    if (best.obstacle >= 0) result.touches.push_back(best);
  }
  return result;
}

absl::Status GraspEvaluator::Impl::MeasureContacts(const GroundTruthScene& scene,
                                                   GraspVerdict* verdict) const {
  std::array<std::vector<Touch>, 2> touches;
  std::array<std::map<int, int>, 2> counts;  // Obstacle -> touching samples, per finger.
  for (int f = 0; f < 2; ++f) {
    FingerTouches finger = Touches(scene, verdict->X_WG, verdict->width, f);
    touches[f] = std::move(finger.touches);
    verdict->penetration = std::max(verdict->penetration, finger.penetration);
    for (const Touch& t : touches[f]) ++counts[f][t.obstacle];
    int most = 0;
    for (const auto& [obstacle, count] : counts[f]) {
      if (count > most) {
        most = count;
        verdict->finger_object[f] = scene.obstacle(obstacle).name;
      }
    }
  }
  // The object both fingers touch, with the most samples on its weaker side.
  int object = -1;
  int best = 0;
  for (const auto& [obstacle, count] : counts[0]) {
    const auto other = counts[1].find(obstacle);
    if (other == counts[1].end()) continue;
    if (std::min(count, other->second) > best) {
      best = std::min(count, other->second);
      object = obstacle;
    }
  }
  if (object < 0) return absl::OkStatus();
  const SceneObstacle& target = scene.obstacle(object);
  verdict->object = target.name;
  verdict->object_id = target.object_id;
  double sum_squared = 0.0;
  std::vector<Touch> contacts;
  for (int f = 0; f < 2; ++f) {
    std::vector<Touch> on_target;
    for (const Touch& t : touches[f]) {
      if (t.obstacle == object) on_target.push_back(t);
    }
    verdict->finger_samples[f] = static_cast<int>(on_target.size());
    verdict->contact_area[f] = area_per_sample[f] * static_cast<double>(on_target.size());
    double closest = std::numeric_limits<double>::infinity();
    for (const Touch& t : on_target) {
      sum_squared += t.signed_distance * t.signed_distance;
      closest = std::min(closest, t.signed_distance);
    }
    // Where the squeezing jaw touches first: the finger's closest samples, or all of the
    // samples where it already sinks into the object.
    const double band = std::max(closest, 0.0) + options.contact_band;
    std::vector<Touch> first;
    for (const Touch& t : on_target) {
      if (t.signed_distance <= band) first.push_back(t);
    }
    Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(first.size()));
    for (Eigen::Index k = 0; k < points.cols(); ++k) points.col(k) = first[k].p_WC;
    for (int k : FarthestPoints(points, options.max_contacts_per_finger)) {
      contacts.push_back(first[k]);
    }
  }
  verdict->fit_error = std::sqrt(
      sum_squared / static_cast<double>(verdict->finger_samples[0] + verdict->finger_samples[1]));
  const auto num_contacts = static_cast<Eigen::Index>(contacts.size());
  Eigen::Matrix3Xd p_WC(3, num_contacts);
  Eigen::Matrix3Xd n_W(3, num_contacts);
  for (Eigen::Index k = 0; k < num_contacts; ++k) {
    p_WC.col(k) = contacts[k].p_WC;
    n_W.col(k) = contacts[k].n_W;
  }
  verdict->contact_points = static_cast<int>(contacts.size());
  absl::StatusOr<ForceClosureResult> closure =
      EvaluateForceClosure(p_WC, n_W, target.p_Wcom, std::max(target.radius, 1e-3),
                           {.friction_coefficient = options.friction_coefficient,
                            .cone_edges = options.friction_cone_edges,
                            .min_epsilon = options.min_epsilon});
  if (!closure.ok()) return closure.status();
  verdict->force_closure = closure->force_closure;
  verdict->epsilon = closure->force_closure ? closure->epsilon : 0.0;
  return absl::OkStatus();
}

absl::StatusOr<GraspEvaluator> GraspEvaluator::Create(const GripperModel& gripper,
                                                      const GraspEvaluationOptions& options) {
  FITGRASP_RETURN_IF_ERROR(Validate(options));
  absl::StatusOr<GripperCollisionModel> collision = GripperCollisionModel::Create(gripper);
  if (!collision.ok()) return collision.status();
  auto impl = std::make_unique<Impl>(gripper, *std::move(collision), options);
  for (int f = 0; f < 2; ++f) {
    const FingerSpec& finger = gripper.spec().fingers[f];
    absl::StatusOr<PointCloud> samples = SampleMeshSurface(
        finger.contact,
        {.spacing = options.contact_sample_spacing, .seed = static_cast<uint64_t>(f + 1)});
    if (!samples.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("finger '", finger.name, "' contact faces: ", samples.status().message()));
    }
    impl->p_GS[f] = samples->points;
    impl->n_GS[f] = samples->normals;
    impl->area_per_sample[f] = SurfaceArea(finger.contact) / samples->size();
  }
  return GraspEvaluator(std::move(impl));
}

GraspEvaluator::GraspEvaluator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GraspEvaluator::~GraspEvaluator() = default;
GraspEvaluator::GraspEvaluator(GraspEvaluator&&) noexcept = default;
GraspEvaluator& GraspEvaluator::operator=(GraspEvaluator&&) noexcept = default;

const GraspEvaluationOptions& GraspEvaluator::options() const { return impl_->options; }

absl::StatusOr<GraspVerdict> GraspEvaluator::Evaluate(const GroundTruthScene& scene,
                                                      const PlannedGrasp& grasp) const {
  return EvaluateInWorld(scene, scene.X_WC() * grasp.X_CG, grasp.width, grasp.pregrasp_width);
}

absl::StatusOr<GraspVerdict> GraspEvaluator::EvaluateInWorld(
    const GroundTruthScene& scene, const Eigen::Isometry3d& X_WG, double width,
    std::optional<double> pregrasp_width) const {
  const auto start = std::chrono::steady_clock::now();
  if (!X_WG.matrix().allFinite() || !std::isfinite(width) || !(width > 0.0) ||
      (pregrasp_width.has_value() && !std::isfinite(*pregrasp_width))) {
    return absl::InvalidArgumentError(
        absl::StrCat("grasp pose must be finite and width > 0, got width ", width));
  }
  const Impl& m = *impl_;
  GraspVerdict v;
  v.X_WG = X_WG;
  v.width = width;
  v.width_in_range =
      width >= m.gripper.min_width() - kWidthSlack && width <= m.gripper.max_width() + kWidthSlack;
  // The approach opening, released from the part's side (wider for an external grip, narrower
  // for an internal one) and within the stroke.
  const double sign = m.gripper.release_sign();
  const double requested = pregrasp_width.value_or(width + sign * m.options.approach_opening);
  v.approach_width = sign > 0.0 ? std::max(width, std::min(requested, m.gripper.max_width()))
                                : std::min(width, std::max(requested, m.gripper.min_width()));
  // (a) The contact faces may sink up to contact_allowance: check the fingers retreated by it
  // (jaw width ± 2·allowance); the palm and wrist do not depend on the width.
  v.hits = m.Hits(scene, X_WG, width + sign * 2.0 * m.gripper.spec().contact_allowance,
                  kAllGripperParts, CollisionPhase::kGrasp, 0.0);
  v.collision_free = v.hits.empty();
  if (m.options.approach_distance > 0.0) m.CheckApproach(scene, &v);
  // (b) and (c).
  FITGRASP_RETURN_IF_ERROR(m.MeasureContacts(scene, &v));
  const bool first_touches = !v.finger_object[0].empty();
  const bool second_touches = !v.finger_object[1].empty();
  if (!v.width_in_range) {
    v.reason = "width_out_of_range";
  } else if (!v.hits.empty()) {
    const CollisionHit& hit = v.hits.front();
    v.reason = absl::StrCat(CollisionPhaseName(hit.phase), ":", hit.part_kind, ":", hit.obstacle);
  } else if (!first_touches && !second_touches) {
    v.reason = "no_contact";
  } else if (!first_touches || !second_touches) {
    v.reason = "one_finger_contact";
  } else if (v.object.empty()) {
    v.reason = "different_objects";
  } else if (!v.force_closure) {
    v.reason = "no_force_closure";
  } else {
    v.reason = "ok";
    v.success = true;
  }
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace fitgrasp
