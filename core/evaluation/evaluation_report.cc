#include "core/evaluation/evaluation_report.h"

#include <cmath>
#include <cstdio>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include <nlohmann/json.hpp>

namespace fitgrasp {
namespace {

using nlohmann::json;

json Number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

template <typename T>
json Optional(const std::optional<T>& x) {
  return x.has_value() ? json(*x) : json(nullptr);
}

}  // namespace

std::string VerdictJsonLine(const SceneEvaluation& evaluation, int index) {
  const GraspVerdict& v = evaluation.verdicts.at(index);
  const PlannedGrasp& g = evaluation.grasps.at(index);
  const Eigen::Vector3d p = v.X_WG.translation();
  const Eigen::Quaterniond q(v.X_WG.linear());
  json hits = json::array();
  for (const CollisionHit& h : v.hits) {
    hits.push_back({{"phase", CollisionPhaseName(h.phase)},
                    {"part", h.part},
                    {"obstacle", h.obstacle},
                    {"at", h.at}});
  }
  const json j = {{"scene", evaluation.scene},
                  {"index", index},
                  {"line", g.line},
                  {"gripper", g.gripper ? json(*g.gripper) : json(nullptr)},
                  {"success", v.success},
                  {"reason", v.reason},
                  {"width", v.width},
                  {"approach_width", v.approach_width},
                  {"position_W", {p.x(), p.y(), p.z()}},
                  {"quaternion_wxyz_W", {q.w(), q.x(), q.y(), q.z()}},
                  {"width_in_range", v.width_in_range},
                  {"collision_free", v.collision_free},
                  {"approach_free", v.approach_free},
                  {"object", v.object.empty() ? json(nullptr) : json(v.object)},
                  {"object_id", v.object_id >= 0 ? json(v.object_id) : json(nullptr)},
                  {"finger_objects",
                   {v.finger_object[0].empty() ? json(nullptr) : json(v.finger_object[0]),
                    v.finger_object[1].empty() ? json(nullptr) : json(v.finger_object[1])}},
                  {"contact_area", {v.contact_area[0], v.contact_area[1]}},
                  {"contact_samples", {v.finger_samples[0], v.finger_samples[1]}},
                  {"fit_error", Number(v.fit_error)},
                  {"penetration", v.penetration},
                  {"force_closure", v.force_closure},
                  {"epsilon", v.epsilon},
                  {"contact_points", v.contact_points},
                  {"hits", hits},
                  {"planned",
                   {{"fit_error", Optional(g.fit_error)},
                    {"collision_free", Optional(g.collision_free)},
                    {"score", Optional(g.score)},
                    {"rank", Optional(g.rank)}}},
                  {"seconds", v.seconds}};
  return j.dump();
}

std::string SummaryJsonLine(const EvaluationSummary& s) {
  json failures = json::object();
  for (const auto& [reason, count] : s.failures) failures[reason] = count;
  const json j = {{"summary",
                   {{"scenes", s.scenes},
                    {"grasps", s.grasps},
                    {"successes", s.successes},
                    {"success_rate", s.success_rate},
                    {"collisions", s.collisions},
                    {"approach_collisions", s.approach_collisions},
                    {"collision_rate", s.collision_rate},
                    {"grasps_per_scene", s.grasps_per_scene},
                    {"top1_scenes", s.top1_scenes},
                    {"top1_successes", s.top1_successes},
                    {"top1_success_rate", s.top1_success_rate},
                    {"contact_grasps", s.contact_grasps},
                    {"mean_contact_area", s.mean_contact_area},
                    {"mean_fit_error", s.mean_fit_error},
                    {"mean_epsilon", s.mean_epsilon},
                    {"mean_seconds", s.mean_seconds},
                    {"failures", failures}}}};
  return j.dump();
}

std::string VerdictTable(const SceneEvaluation& evaluation) {
  std::string out = absl::StrFormat("scene %s: %d grasps\n", evaluation.scene,
                                    static_cast<int>(evaluation.verdicts.size()));
  absl::StrAppendFormat(&out, "%5s %5s %-8s %-34s %8s %-10s %9s %9s %8s %8s %6s\n", "#", "line",
                        "verdict", "reason", "width_mm", "object", "area0_mm2", "area1_mm2",
                        "fit_mm", "epsilon", "ms");
  for (size_t i = 0; i < evaluation.verdicts.size(); ++i) {
    const GraspVerdict& v = evaluation.verdicts[i];
    absl::StrAppendFormat(
        &out, "%5d %5d %-8s %-34s %8.2f %-10s %9.1f %9.1f %8s %8.4f %6.1f\n", static_cast<int>(i),
        evaluation.grasps[i].line, v.success ? "success" : "FAIL", v.reason, 1e3 * v.width,
        v.object.empty() ? "-" : v.object, 1e6 * v.contact_area[0], 1e6 * v.contact_area[1],
        std::isfinite(v.fit_error) ? absl::StrFormat("%.3f", 1e3 * v.fit_error) : "-", v.epsilon,
        1e3 * v.seconds);
  }
  return out;
}

std::string SummaryTable(const EvaluationSummary& s) {
  std::string out;
  auto row = [&out](const std::string& name, const std::string& value) {
    absl::StrAppendFormat(&out, "  %-24s %s\n", name, value);
  };
  out += "summary\n";
  row("scenes", absl::StrCat(s.scenes));
  row("grasps", absl::StrCat(s.grasps));
  row("grasps per scene", absl::StrFormat("%.2f", s.grasps_per_scene));
  row("success rate",
      absl::StrFormat("%.1f %% (%d/%d)", 100.0 * s.success_rate, s.successes, s.grasps));
  row("collision rate",
      absl::StrFormat("%.1f %% (%d at the pose, %d on approach/closing)", 100.0 * s.collision_rate,
                      s.collisions, s.approach_collisions));
  row("top-1 success rate", absl::StrFormat("%.1f %% (%d/%d scenes)", 100.0 * s.top1_success_rate,
                                            s.top1_successes, s.top1_scenes));
  row("mean contact area", absl::StrFormat("%.1f mm^2 per finger (%d grasps)",
                                           1e6 * s.mean_contact_area, s.contact_grasps));
  row("mean fit error", absl::StrFormat("%.3f mm", 1e3 * s.mean_fit_error));
  row("mean epsilon", absl::StrFormat("%.4f (successes)", s.mean_epsilon));
  row("mean eval time", absl::StrFormat("%.1f ms per grasp", 1e3 * s.mean_seconds));
  std::string failures;
  for (const auto& [reason, count] : s.failures) {
    absl::StrAppend(&failures, failures.empty() ? "" : ", ", reason, " ", count);
  }
  row("failures", failures.empty() ? "none" : failures);
  return out;
}

}  // namespace fitgrasp
