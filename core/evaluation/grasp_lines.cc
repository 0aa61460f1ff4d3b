#include "core/evaluation/grasp_lines.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>

#include "absl/strings/str_cat.h"
#include <nlohmann/json.hpp>

namespace fitgrasp {
namespace {

using nlohmann::json;

class LineReader {
 public:
  LineReader(const std::string& source, int line) : where_(absl::StrCat(source, ":", line)) {}

  absl::Status Error(const std::string& what) const {
    return absl::InvalidArgumentError(absl::StrCat(where_, ": ", what));
  }

  absl::StatusOr<double> Number(const json& value, const std::string& field) const {
    if (value.is_null()) {
      return Error(absl::StrCat("field '", field, "' is null (a NaN is printed as null)"));
    }
    if (!value.is_number()) {
      return Error(absl::StrCat("field '", field, "' must be a number, got ", value.dump()));
    }
    const double x = value.get<double>();
    if (!std::isfinite(x)) return Error(absl::StrCat("field '", field, "' is not finite"));
    return x;
  }

  absl::StatusOr<std::vector<double>> Numbers(const json& object, const std::string& field,
                                              size_t count) const {
    if (!object.contains(field)) return Error(absl::StrCat("field '", field, "' is missing"));
    const json& value = object.at(field);
    if (!value.is_array() || value.size() != count) {
      return Error(absl::StrCat("field '", field, "' must be an array of ", count, " numbers, got ",
                                value.dump()));
    }
    std::vector<double> numbers;
    for (size_t i = 0; i < count; ++i) {
      absl::StatusOr<double> x = Number(value[i], absl::StrCat(field, "[", i, "]"));
      if (!x.ok()) return x.status();
      numbers.push_back(*x);
    }
    return numbers;
  }

  absl::StatusOr<std::optional<double>> OptionalNumber(const json& object,
                                                       const std::string& field) const {
    if (!object.contains(field) || object.at(field).is_null()) return std::optional<double>();
    absl::StatusOr<double> x = Number(object.at(field), field);
    if (!x.ok()) return x.status();
    return std::optional<double>(*x);
  }

 private:
  std::string where_;
};

absl::StatusOr<PlannedGrasp> ParseGrasp(const json& object, const LineReader& r) {
  PlannedGrasp g;
  absl::StatusOr<std::vector<double>> p = r.Numbers(object, "position", 3);
  if (!p.ok()) return p.status();
  absl::StatusOr<std::vector<double>> q = r.Numbers(object, "quaternion_wxyz", 4);
  if (!q.ok()) return q.status();
  const Eigen::Quaterniond quaternion((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
  if (std::abs(quaternion.norm() - 1.0) > kQuaternionNormTolerance) {
    return r.Error(absl::StrCat("field 'quaternion_wxyz' is not a unit quaternion (norm ",
                                quaternion.norm(), ")"));
  }
  g.X_CG.linear() = quaternion.normalized().toRotationMatrix();
  g.X_CG.translation() = Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
  if (!object.contains("width")) return r.Error("field 'width' is missing");
  absl::StatusOr<double> width = r.Number(object.at("width"), "width");
  if (!width.ok()) return width.status();
  if (!(*width > 0.0)) return r.Error(absl::StrCat("field 'width' must be > 0 m, got ", *width));
  g.width = *width;
  absl::StatusOr<std::optional<double>> pregrasp = r.OptionalNumber(object, "pregrasp_width");
  if (!pregrasp.ok()) return pregrasp.status();
  // Wider than `width` for an external grip, narrower for an internal one (the evaluator
  // knows the gripper and ignores an opening on the wrong side).
  if (pregrasp->has_value() && !(**pregrasp > 0.0)) {
    return r.Error(absl::StrCat("field 'pregrasp_width' (", **pregrasp, " m) must be > 0"));
  }
  g.pregrasp_width = *pregrasp;
  absl::StatusOr<std::optional<double>> fit_error = r.OptionalNumber(object, "fit_error");
  if (!fit_error.ok()) return fit_error.status();
  g.fit_error = *fit_error;
  absl::StatusOr<std::optional<double>> score = r.OptionalNumber(object, "score");
  if (!score.ok()) return score.status();
  g.score = *score;
  if (object.contains("collision_free") && !object.at("collision_free").is_null()) {
    if (!object.at("collision_free").is_boolean()) {
      return r.Error("field 'collision_free' must be true or false");
    }
    g.collision_free = object.at("collision_free").get<bool>();
  }
  if (object.contains("rank") && !object.at("rank").is_null()) {
    if (!object.at("rank").is_number_integer()) return r.Error("field 'rank' must be an integer");
    g.rank = object.at("rank").get<int>();
  }
  if (object.contains("gripper") && !object.at("gripper").is_null()) {
    const json& name = object.at("gripper");
    if (!name.is_string() || name.get<std::string>().empty()) {
      return r.Error("field 'gripper' must be a gripper's name (a non-empty string)");
    }
    g.gripper = name.get<std::string>();
  }
  return g;
}

}  // namespace

absl::StatusOr<std::vector<PlannedGrasp>> ParseGraspLines(const std::string& text,
                                                          const std::string& source) {
  std::vector<PlannedGrasp> grasps;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const LineReader r(source, number);
    json object;
    try {
      object = json::parse(line);
    } catch (const json::exception& e) {
      return r.Error(absl::StrCat("not valid JSON: ", e.what()));
    }
    if (!object.is_object()) return r.Error("expected a JSON object per line");
    if (object.contains("summary")) continue;
    absl::StatusOr<PlannedGrasp> grasp = ParseGrasp(object, r);
    if (!grasp.ok()) return grasp.status();
    grasp->line = number;
    grasps.push_back(*std::move(grasp));
  }
  return grasps;
}

absl::StatusOr<std::vector<PlannedGrasp>> LoadGraspLines(const std::string& path) {
  std::stringstream text;
  if (path == "-") {
    text << std::cin.rdbuf();
    return ParseGraspLines(text.str(), "<stdin>");
  }
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("grasp file not found: '", path, "'"));
  text << in.rdbuf();
  return ParseGraspLines(text.str(), path);
}

}  // namespace fitgrasp
