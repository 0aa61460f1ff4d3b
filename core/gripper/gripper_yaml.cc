#include "core/gripper/gripper_yaml.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include <yaml-cpp/yaml.h>

#include "core/common/data_path.h"
#include "core/common/status_macros.h"
#include "core/geometry/mesh_io.h"
#include "core/gripper/gripper_model_internal.h"

namespace fitgrasp {
namespace {

constexpr int kFormatVersion = 1;

// Reads typed fields with errors that name the source, line, column and dotted field path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  absl::Status Error(const YAML::Node& node, const std::string& field,
                     const std::string& what) const {
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          source_, ":", mark.line + 1, ":", mark.column + 1, ": field '", field, "': ", what));
    }
    return absl::InvalidArgumentError(absl::StrCat(source_, ": field '", field, "': ", what));
  }

  absl::Status CheckKeys(const YAML::Node& map, const std::string& field,
                         const std::set<std::string>& allowed) const {
    if (!map.IsMap()) return Error(map, field, "expected a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        return Error(kv.first, field.empty() ? key : field + "." + key,
                     absl::StrCat("unknown field (allowed: ", absl::StrJoin(allowed, ", "), ")"));
      }
    }
    return absl::OkStatus();
  }

  std::string Where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return source_;
    return absl::StrCat(source_, ":", mark.line + 1, ":", mark.column + 1);
  }

  absl::StatusOr<double> Number(const YAML::Node& parent, const std::string& key,
                                const std::string& field, std::optional<double> fallback) const {
    const YAML::Node node = parent[key];
    if (!node) {
      if (fallback) return *fallback;
      return Error(parent, field, "missing required number");
    }
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      return Error(node, field, absl::StrCat("expected a finite number, got '", Text(node), "'"));
    }
    return value;
  }

  absl::StatusOr<std::string> String(const YAML::Node& parent, const std::string& key,
                                     const std::string& field,
                                     std::optional<std::string> fallback) const {
    const YAML::Node node = parent[key];
    if (!node) {
      if (fallback) return *fallback;
      return Error(parent, field, "missing required string");
    }
    if (!node.IsScalar()) return Error(node, field, "expected a string");
    return node.as<std::string>();
  }

  absl::StatusOr<Eigen::Vector3d> Vector(const YAML::Node& parent, const std::string& key,
                                         const std::string& field,
                                         std::optional<Eigen::Vector3d> fallback) const {
    const YAML::Node node = parent[key];
    if (!node) {
      if (fallback) return *fallback;
      return Error(parent, field, "missing required [x, y, z]");
    }
    if (!node.IsSequence() || node.size() != 3) {
      return Error(node, field, absl::StrCat("expected [x, y, z], got '", Text(node), "'"));
    }
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      double value = 0.0;
      if (!YAML::convert<double>::decode(node[i], value) || !std::isfinite(value)) {
        return Error(node[i], field,
                     absl::StrCat("element ", i, " is not a finite number: '", Text(node[i]), "'"));
      }
      v[i] = value;
    }
    return v;
  }

  // {xyz: [..], rpy: [..]} (rpy = fixed-axis roll, pitch, yaw in radians).
  absl::StatusOr<Eigen::Isometry3d> Pose(const YAML::Node& node, const std::string& field,
                                         double scale) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (!node) return X;
    FITGRASP_RETURN_IF_ERROR(CheckKeys(node, field, {"xyz", "rpy"}));
    FITGRASP_ASSIGN_OR_RETURN(
        const Eigen::Vector3d xyz,
        Vector(node, "xyz", field + ".xyz", Eigen::Vector3d(Eigen::Vector3d::Zero())));
    FITGRASP_ASSIGN_OR_RETURN(
        const Eigen::Vector3d rpy,
        Vector(node, "rpy", field + ".rpy", Eigen::Vector3d(Eigen::Vector3d::Zero())));
    X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    X.translation() = xyz * scale;
    return X;
  }

  static std::string Text(const YAML::Node& node) {
    std::stringstream ss;
    ss << node;
    std::string s = ss.str();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
  }

 private:
  std::string source_;
};

Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& R) {
  // Inverse of Rz(yaw)·Ry(pitch)·Rx(roll).
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

absl::StatusOr<GripperSpec> ParseRoot(const YAML::Node& root, const Reader& r,
                                      const MeshResolver& resolve_mesh) {
  FITGRASP_RETURN_IF_ERROR(
      r.CheckKeys(root, "",
                  {"format_version", "name", "description", "units", "frame", "width", "fingers",
                   "grip", "palm", "wrist", "flange", "sampling", "collision", "planner"}));
  FITGRASP_ASSIGN_OR_RETURN(const double version,
                            r.Number(root, "format_version", "format_version", std::nullopt));
  if (version != kFormatVersion) {
    return r.Error(
        root["format_version"], "format_version",
        absl::StrCat("unsupported version ", version, " (this build reads ", kFormatVersion, ")"));
  }
  GripperSpec spec;
  FITGRASP_ASSIGN_OR_RETURN(spec.name, r.String(root, "name", "name", std::nullopt));
  if (spec.name.empty() ||
      spec.name.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
          std::string::npos) {
    return r.Error(root["name"], "name",
                   absl::StrCat("'", spec.name, "' must be non-empty letters, digits, _ . -"));
  }
  FITGRASP_ASSIGN_OR_RETURN(spec.description,
                            r.String(root, "description", "description", std::string()));
  FITGRASP_ASSIGN_OR_RETURN(const std::string units, r.String(root, "units", "units", "m"));
  double scale = 1.0;
  if (units == "mm") {
    scale = 0.001;
  } else if (units != "m") {
    return r.Error(root["units"], "units", absl::StrCat("expected 'm' or 'mm', got '", units, "'"));
  }

  FITGRASP_ASSIGN_OR_RETURN(const std::string grip, r.String(root, "grip", "grip", "external"));
  if (grip == "internal") {
    spec.grip = GripKind::kInternal;
  } else if (grip != "external") {
    return r.Error(root["grip"], "grip",
                   absl::StrCat("expected 'external' or 'internal', got '", grip, "'"));
  }

  // The CAD frame U the file is written in, and its map into G.
  const YAML::Node frame = root["frame"];
  Eigen::Vector3d jaw = Eigen::Vector3d::UnitY();
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  if (frame) {
    FITGRASP_RETURN_IF_ERROR(r.CheckKeys(frame, "frame", {"jaw_axis", "approach_axis", "origin"}));
    FITGRASP_ASSIGN_OR_RETURN(jaw, r.Vector(frame, "jaw_axis", "frame.jaw_axis", jaw));
    FITGRASP_ASSIGN_OR_RETURN(approach,
                              r.Vector(frame, "approach_axis", "frame.approach_axis", approach));
    FITGRASP_ASSIGN_OR_RETURN(origin, r.Vector(frame, "origin", "frame.origin", origin));
    if (jaw.norm() < 1e-9 || approach.norm() < 1e-9 ||
        std::abs(jaw.normalized().dot(approach.normalized())) > 1e-6) {
      return r.Error(frame, "frame", "jaw_axis and approach_axis must be non-zero and orthogonal");
    }
  }
  Eigen::Matrix3d R_GU;
  const Eigen::Vector3d y = jaw.normalized();
  const Eigen::Vector3d z = approach.normalized();
  R_GU.row(0) = y.cross(z);
  R_GU.row(1) = y;
  R_GU.row(2) = z;
  Eigen::Isometry3d X_GU = Eigen::Isometry3d::Identity();
  X_GU.linear() = R_GU;
  X_GU.translation() = -R_GU * (origin * scale);

  const YAML::Node width = root["width"];
  if (!width) return r.Error(root, "width", "missing required mapping {min, max, initial}");
  FITGRASP_RETURN_IF_ERROR(r.CheckKeys(width, "width", {"min", "max", "initial", "reference"}));
  FITGRASP_ASSIGN_OR_RETURN(spec.min_width, r.Number(width, "min", "width.min", std::nullopt));
  FITGRASP_ASSIGN_OR_RETURN(spec.max_width, r.Number(width, "max", "width.max", std::nullopt));
  FITGRASP_ASSIGN_OR_RETURN(spec.initial_width,
                            r.Number(width, "initial", "width.initial", std::nullopt));
  FITGRASP_ASSIGN_OR_RETURN(spec.reference_width,
                            r.Number(width, "reference", "width.reference", spec.initial_width));
  spec.min_width *= scale;
  spec.max_width *= scale;
  spec.initial_width *= scale;
  spec.reference_width *= scale;
  if (!(spec.min_width > 0 && spec.min_width <= spec.initial_width &&
        spec.initial_width <= spec.max_width)) {
    return r.Error(width, "width",
                   absl::StrCat("need 0 < min <= initial <= max, got min=", spec.min_width,
                                " initial=", spec.initial_width, " max=", spec.max_width, " m"));
  }
  if (spec.max_width > internal::kMaxJawWidth) {
    return r.Error(width["max"], "width.max",
                   absl::StrCat(spec.max_width, " m is over ", internal::kMaxJawWidth,
                                " m: a file in millimetres needs 'units: mm'"));
  }
  if (!(spec.reference_width > 0)) {
    return r.Error(width["reference"], "width.reference",
                   absl::StrCat("must be > 0, got ", spec.reference_width, " m"));
  }

  auto load_mesh = [&](const YAML::Node& parent, const std::string& key,
                       const std::string& field) -> absl::StatusOr<TriangleMesh> {
    FITGRASP_ASSIGN_OR_RETURN(const std::string path, r.String(parent, key, field, std::nullopt));
    auto mesh = resolve_mesh(path, scale);
    if (!mesh.ok()) {
      // Keep the resolver's code (kNotFound for a missing file), add where the path was written.
      const absl::Status located =
          r.Error(parent[key], field, std::string(mesh.status().message()));
      return absl::Status(mesh.status().code(), located.message());
    }
    return TransformMesh(*mesh, X_GU);
  };

  const YAML::Node fingers = root["fingers"];
  if (!fingers || !fingers.IsSequence() || fingers.size() != 2) {
    return r.Error(fingers ? fingers : root, "fingers",
                   "expected a list of exactly two fingers (sides negative and positive)");
  }
  bool seen[2] = {false, false};
  // Where each finger's contact mesh was named (by side index), for the checks at the end.
  std::array<YAML::Node, 2> contact_nodes;
  std::array<std::string, 2> contact_fields;
  for (size_t i = 0; i < 2; ++i) {
    const YAML::Node f = fingers[i];
    const std::string field = absl::StrCat("fingers[", i, "]");
    FITGRASP_RETURN_IF_ERROR(r.CheckKeys(f, field, {"name", "side", "body", "contact"}));
    FITGRASP_ASSIGN_OR_RETURN(const std::string side,
                              r.String(f, "side", field + ".side", std::nullopt));
    if (side != "negative" && side != "positive") {
      return r.Error(f["side"], field + ".side",
                     absl::StrCat("expected 'negative' or 'positive', got '", side, "'"));
    }
    const int index = side == "negative" ? 0 : 1;
    if (seen[index]) return r.Error(f["side"], field + ".side", "two fingers on side " + side);
    seen[index] = true;
    FingerSpec& finger = spec.fingers[index];
    finger.side = index == 0 ? -1 : 1;
    FITGRASP_ASSIGN_OR_RETURN(finger.name, r.String(f, "name", field + ".name", side));
    FITGRASP_ASSIGN_OR_RETURN(finger.body, load_mesh(f, "body", field + ".body"));
    FITGRASP_ASSIGN_OR_RETURN(finger.contact, load_mesh(f, "contact", field + ".contact"));
    contact_nodes[index] = f["contact"];
    contact_fields[index] = field + ".contact";
  }

  if (const YAML::Node palm = root["palm"]) {
    if (!palm.IsSequence()) return r.Error(palm, "palm", "expected a list of boxes or meshes");
    for (size_t i = 0; i < palm.size(); ++i) {
      const YAML::Node p = palm[i];
      const std::string field = absl::StrCat("palm[", i, "]");
      FITGRASP_RETURN_IF_ERROR(r.CheckKeys(p, field, {"name", "box", "mesh"}));
      if (p["box"]) {
        const YAML::Node b = p["box"];
        FITGRASP_RETURN_IF_ERROR(r.CheckKeys(b, field + ".box", {"size", "xyz", "rpy"}));
        GripperBox box;
        FITGRASP_ASSIGN_OR_RETURN(box.name, r.String(p, "name", field + ".name", field));
        FITGRASP_ASSIGN_OR_RETURN(box.size, r.Vector(b, "size", field + ".box.size", std::nullopt));
        box.size *= scale;
        if ((box.size.array() <= 0).any()) {
          return r.Error(b["size"], field + ".box.size", "every edge must be > 0");
        }
        YAML::Node pose;
        if (b["xyz"]) pose["xyz"] = b["xyz"];
        if (b["rpy"]) pose["rpy"] = b["rpy"];
        FITGRASP_ASSIGN_OR_RETURN(const Eigen::Isometry3d X_UB,
                                  r.Pose(pose, field + ".box", scale));
        box.X_GB = X_GU * X_UB;
        spec.palm_boxes.push_back(box);
      } else if (p["mesh"]) {
        FITGRASP_ASSIGN_OR_RETURN(TriangleMesh mesh, load_mesh(p, "mesh", field + ".mesh"));
        spec.palm_meshes.push_back(std::move(mesh));
      } else {
        return r.Error(p, field, "expected 'box' or 'mesh'");
      }
    }
  }

  if (const YAML::Node wrist = root["wrist"]) {
    if (!wrist.IsSequence()) return r.Error(wrist, "wrist", "expected a list of cylinders");
    for (size_t i = 0; i < wrist.size(); ++i) {
      const YAML::Node w = wrist[i];
      const std::string field = absl::StrCat("wrist[", i, "]");
      FITGRASP_RETURN_IF_ERROR(r.CheckKeys(w, field, {"name", "cylinder"}));
      const YAML::Node c = w["cylinder"];
      if (!c) return r.Error(w, field, "expected 'cylinder'");
      FITGRASP_RETURN_IF_ERROR(
          r.CheckKeys(c, field + ".cylinder", {"radius", "length", "xyz", "rpy"}));
      GripperCylinder cyl;
      FITGRASP_ASSIGN_OR_RETURN(cyl.name, r.String(w, "name", field + ".name", field));
      FITGRASP_ASSIGN_OR_RETURN(cyl.radius,
                                r.Number(c, "radius", field + ".cylinder.radius", std::nullopt));
      FITGRASP_ASSIGN_OR_RETURN(cyl.length,
                                r.Number(c, "length", field + ".cylinder.length", std::nullopt));
      cyl.radius *= scale;
      cyl.length *= scale;
      if (!(cyl.radius > 0) || !(cyl.length > 0)) {
        return r.Error(c, field + ".cylinder", "radius and length must be > 0");
      }
      YAML::Node pose;
      if (c["xyz"]) pose["xyz"] = c["xyz"];
      if (c["rpy"]) pose["rpy"] = c["rpy"];
      FITGRASP_ASSIGN_OR_RETURN(const Eigen::Isometry3d X_UC,
                                r.Pose(pose, field + ".cylinder", scale));
      cyl.X_GC = X_GU * X_UC;
      spec.wrist_cylinders.push_back(cyl);
    }
  }

  FITGRASP_ASSIGN_OR_RETURN(const Eigen::Isometry3d X_UT, r.Pose(root["flange"], "flange", scale));
  spec.X_GT = X_GU * X_UT;

  if (const YAML::Node s = root["sampling"]) {
    FITGRASP_RETURN_IF_ERROR(r.CheckKeys(s, "sampling", {"contact_spacing"}));
    FITGRASP_ASSIGN_OR_RETURN(
        spec.contact_spacing,
        r.Number(s, "contact_spacing", "sampling.contact_spacing", spec.contact_spacing / scale));
    spec.contact_spacing *= scale;
    if (!(spec.contact_spacing > 0) || spec.contact_spacing > internal::kMaxContactSpacing) {
      return r.Error(s["contact_spacing"], "sampling.contact_spacing",
                     absl::StrCat("must be in (0, ", internal::kMaxContactSpacing, "] m, got ",
                                  spec.contact_spacing, " m"));
    }
  }
  if (const YAML::Node c = root["collision"]) {
    FITGRASP_RETURN_IF_ERROR(r.CheckKeys(c, "collision", {"contact_allowance"}));
    FITGRASP_ASSIGN_OR_RETURN(spec.contact_allowance,
                              r.Number(c, "contact_allowance", "collision.contact_allowance",
                                       spec.contact_allowance / scale));
    spec.contact_allowance *= scale;
    if (!(spec.contact_allowance >= 0) || spec.contact_allowance > internal::kMaxContactAllowance) {
      return r.Error(c["contact_allowance"], "collision.contact_allowance",
                     absl::StrCat("must be in [0, ", internal::kMaxContactAllowance, "] m, got ",
                                  spec.contact_allowance, " m"));
    }
  }
  if (const YAML::Node planner = root["planner"]) {
    if (!planner.IsMap()) return r.Error(planner, "planner", "expected a mapping name: number");
    for (const auto& kv : planner) {
      const std::string name = kv.first.as<std::string>();
      FITGRASP_ASSIGN_OR_RETURN(const double value,
                                r.Number(planner, name, "planner." + name, std::nullopt));
      spec.planner_defaults.push_back({name, value, r.Where(kv.first)});
    }
  }
  // The contact faces must be samplable and face the grasp (GripperModel::Create samples them
  // again with its own seed; checking here ties a failure to the file, line and field).
  for (int index = 0; index < 2; ++index) {
    const auto sampled =
        internal::SampleContactFaces(spec.fingers[index], spec.grip, spec.contact_spacing,
                                     GripperModelOptions{}.sampling_seed + index);
    if (!sampled.ok()) {
      return r.Error(contact_nodes[index], contact_fields[index],
                     std::string(sampled.status().message()));
    }
  }
  return spec;
}

}  // namespace

absl::StatusOr<GripperSpec> ParseGripperYaml(const std::string& yaml_text,
                                             const std::string& source,
                                             const MeshResolver& resolve_mesh) {
  Reader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(source, ":", e.mark.line + 1, ":",
                                                   e.mark.column + 1, ": YAML syntax: ", e.msg));
  }
  if (!root || !root.IsMap()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": expected a YAML mapping"));
  }
  try {
    return ParseRoot(root, reader, resolve_mesh);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ":", e.mark.line + 1, ":", e.mark.column + 1, ": ", e.msg));
  }
}

absl::StatusOr<GripperModel> LoadGripperByNameOrPath(const std::string& gripper,
                                                     const GripperModelOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(gripper, ec) || gripper.find('/') != std::string::npos)
    return LoadGripper(gripper, options);
  const std::string shipped = DataPath("grippers/" + gripper + "/gripper.yaml");
  if (std::filesystem::is_regular_file(shipped, ec)) return LoadGripper(shipped, options);
  return absl::NotFoundError(absl::StrCat(
      "unknown gripper '", gripper, "': no such file or folder, and no shipped '", shipped, "'"));
}

absl::StatusOr<GripperModel> LoadGripper(const std::string& path,
                                         const GripperModelOptions& options) {
  // A gripper folder stands for the gripper.yaml in it.
  std::error_code ec;
  const std::string yaml_path = std::filesystem::is_directory(path, ec)
                                    ? (std::filesystem::path(path) / "gripper.yaml").string()
                                    : path;
  std::ifstream in(yaml_path);
  if (!in) return absl::NotFoundError(absl::StrCat("gripper file not found: '", yaml_path, "'"));
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path folder = std::filesystem::path(yaml_path).parent_path();
  const MeshResolver resolver = [&](const std::string& mesh_path, double scale) {
    const std::filesystem::path p(mesh_path);
    return LoadMesh((p.is_absolute() ? p : folder / p).string(), scale);
  };
  FITGRASP_ASSIGN_OR_RETURN(GripperSpec spec, ParseGripperYaml(text.str(), yaml_path, resolver));
  auto model = GripperModel::Create(std::move(spec), options);
  if (!model.ok()) {
    return absl::Status(model.status().code(),
                        absl::StrCat(yaml_path, ": ", model.status().message()));
  }
  return model;
}

absl::Status SaveGripper(const GripperSpec& spec, const std::string& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return absl::InternalError(absl::StrCat("cannot create '", folder, "': ", ec.message()));
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  auto vec = [&](const Eigen::Vector3d& v) {
    out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
  };
  auto pose = [&](const Eigen::Isometry3d& X) {
    out << YAML::BeginMap << YAML::Key << "xyz" << YAML::Value;
    vec(X.translation());
    out << YAML::Key << "rpy" << YAML::Value;
    vec(RollPitchYaw(X.linear()));
    out << YAML::EndMap;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << kFormatVersion;
  out << YAML::Key << "name" << YAML::Value << spec.name;
  out << YAML::Key << "description" << YAML::Value << spec.description;
  out << YAML::Key << "units" << YAML::Value << "m";
  out << YAML::Key << "grip" << YAML::Value
      << (spec.grip == GripKind::kInternal ? "internal" : "external");
  out << YAML::Key << "width" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value << spec.min_width;
  out << YAML::Key << "max" << YAML::Value << spec.max_width;
  out << YAML::Key << "initial" << YAML::Value << spec.initial_width;
  out << YAML::Key << "reference" << YAML::Value << spec.reference_width;
  out << YAML::EndMap;
  out << YAML::Key << "fingers" << YAML::Value << YAML::BeginSeq;
  for (const FingerSpec& f : spec.fingers) {
    const std::string side = f.side < 0 ? "negative" : "positive";
    const std::string body = "finger_" + side + "_body.stl";
    const std::string contact = "finger_" + side + "_contact.stl";
    FITGRASP_RETURN_IF_ERROR(SaveMeshStl((std::filesystem::path(folder) / body).string(), f.body));
    FITGRASP_RETURN_IF_ERROR(
        SaveMeshStl((std::filesystem::path(folder) / contact).string(), f.contact));
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << f.name << YAML::Key << "side"
        << YAML::Value << side << YAML::Key << "body" << YAML::Value << body << YAML::Key
        << "contact" << YAML::Value << contact << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "palm" << YAML::Value << YAML::BeginSeq;
  for (const GripperBox& b : spec.palm_boxes) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << b.name << YAML::Key << "box"
        << YAML::Value << YAML::BeginMap << YAML::Key << "size" << YAML::Value;
    vec(b.size);
    out << YAML::Key << "xyz" << YAML::Value;
    vec(b.X_GB.translation());
    out << YAML::Key << "rpy" << YAML::Value;
    vec(RollPitchYaw(b.X_GB.linear()));
    out << YAML::EndMap << YAML::EndMap;
  }
  for (size_t i = 0; i < spec.palm_meshes.size(); ++i) {
    const std::string file = absl::StrCat("palm_", i, ".stl");
    FITGRASP_RETURN_IF_ERROR(
        SaveMeshStl((std::filesystem::path(folder) / file).string(), spec.palm_meshes[i]));
    out << YAML::BeginMap << YAML::Key << "mesh" << YAML::Value << file << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "wrist" << YAML::Value << YAML::BeginSeq;
  for (const GripperCylinder& c : spec.wrist_cylinders) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name << YAML::Key << "cylinder"
        << YAML::Value << YAML::BeginMap << YAML::Key << "radius" << YAML::Value << c.radius
        << YAML::Key << "length" << YAML::Value << c.length << YAML::Key << "xyz" << YAML::Value;
    vec(c.X_GC.translation());
    out << YAML::Key << "rpy" << YAML::Value;
    vec(RollPitchYaw(c.X_GC.linear()));
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "flange" << YAML::Value;
  pose(spec.X_GT);
  out << YAML::Key << "sampling" << YAML::Value << YAML::BeginMap << YAML::Key << "contact_spacing"
      << YAML::Value << spec.contact_spacing << YAML::EndMap;
  out << YAML::Key << "collision" << YAML::Value << YAML::BeginMap << YAML::Key
      << "contact_allowance" << YAML::Value << spec.contact_allowance << YAML::EndMap;
  out << YAML::EndMap;
  std::ofstream file(std::filesystem::path(folder) / "gripper.yaml");
  file << "# fitgrasp gripper description (docs/gripper-format.md), written by SaveGripper.\n"
       << out.c_str() << "\n";
  if (!file)
    return absl::InternalError(absl::StrCat("cannot write gripper.yaml in '", folder, "'"));
  return absl::OkStatus();
}

}  // namespace fitgrasp
