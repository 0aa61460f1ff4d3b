#include "core/sim/scene_description.h"

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include <nlohmann/json.hpp>

namespace fitgrasp {
namespace {

using nlohmann::json;

json PoseToJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d p = X.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

// Reads a field with a clear error; `where` is the dotted path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  absl::Status Error(const std::string& where, const std::string& what) const {
    return absl::InvalidArgumentError(absl::StrCat(source_, ": field '", where, "': ", what));
  }

  template <typename T>
  absl::StatusOr<T> Get(const json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) return Error(where, "missing");
    try {
      return j.at(key).get<T>();
    } catch (const json::exception& e) {
      return Error(where, e.what());
    }
  }

  absl::StatusOr<Eigen::Isometry3d> Pose(const json& j, const std::string& where) const {
    auto p = Get<std::vector<double>>(j, "position", where + ".position");
    if (!p.ok()) return p.status();
    auto q = Get<std::vector<double>>(j, "quaternion_wxyz", where + ".quaternion_wxyz");
    if (!q.ok()) return q.status();
    if (p->size() != 3) return Error(where + ".position", "expected 3 numbers");
    if (q->size() != 4) return Error(where + ".quaternion_wxyz", "expected 4 numbers");
    Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
    if (!(quat.norm() > 1e-9)) return Error(where + ".quaternion_wxyz", "zero quaternion");
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = quat.normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
    return X;
  }

 private:
  std::string source_;
};

#define FITGRASP_JSON_GET(lhs, expr)          \
  do {                                        \
    auto value_ = (expr);                     \
    if (!value_.ok()) return value_.status(); \
    lhs = *std::move(value_);                 \
  } while (false)

}  // namespace

const CameraDescription* SceneDescription::CloudCamera() const {
  for (const CameraDescription& c : cameras) {
    if (c.name == cloud_frame) return &c;
  }
  return nullptr;
}

absl::Status SaveSceneDescription(const SceneDescription& scene, const std::string& path) {
  json j;
  j["format"] = "fitgrasp-scene";
  j["version"] = scene.version;
  j["seed"] = scene.seed;
  j["generator"] = scene.generator;
  j["frames"] = {{"world", "W: z up, origin at the bin's inner floor centre"},
                 {"cloud", scene.cloud_frame}};
  j["bin"] = {{"inner_size", {scene.bin.inner_size.x(), scene.bin.inner_size.y()}},
              {"wall_height", scene.bin.wall_height},
              {"wall_thickness", scene.bin.wall_thickness},
              {"floor_thickness", scene.bin.floor_thickness},
              {"X_WB", PoseToJson(scene.bin.X_WB)},
              {"mesh", scene.bin.mesh}};
  j["objects"] = json::array();
  for (const SceneObject& o : scene.objects) {
    j["objects"].push_back({{"id", o.id},
                            {"name", o.name},
                            {"category", o.category},
                            {"library_id", o.library_id},
                            {"mesh", o.mesh},
                            {"X_WO", PoseToJson(o.X_WO)}});
  }
  j["cameras"] = json::array();
  for (const CameraDescription& c : scene.cameras) {
    j["cameras"].push_back({{"name", c.name},
                            {"width", c.width},
                            {"height", c.height},
                            {"fx", c.fx},
                            {"fy", c.fy},
                            {"cx", c.cx},
                            {"cy", c.cy},
                            {"X_WC", PoseToJson(c.X_WC)},
                            {"depth_png", c.depth_png},
                            {"depth_scale", c.depth_scale}});
  }
  j["cloud"] = {
      {"file", scene.cloud}, {"frame", scene.cloud_frame}, {"points", scene.cloud_points}};
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) return absl::InternalError(absl::StrCat("cannot write scene description '", path, "'"));
  return absl::OkStatus();
}

absl::StatusOr<SceneDescription> LoadSceneDescription(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("scene description not found: '", path, "'"));
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not valid JSON: ", e.what()));
  }
  const Reader r(path);
  SceneDescription s;
  std::string format;
  FITGRASP_JSON_GET(format, r.Get<std::string>(j, "format", "format"));
  if (format != "fitgrasp-scene")
    return r.Error("format", "expected 'fitgrasp-scene', got '" + format + "'");
  FITGRASP_JSON_GET(s.version, r.Get<int>(j, "version", "version"));
  if (s.version != 1) return r.Error("version", absl::StrCat("unsupported version ", s.version));
  FITGRASP_JSON_GET(s.seed, r.Get<uint64_t>(j, "seed", "seed"));
  FITGRASP_JSON_GET(s.generator, r.Get<std::string>(j, "generator", "generator"));
  const json& bin = j.value("bin", json());
  std::vector<double> inner;
  FITGRASP_JSON_GET(inner, r.Get<std::vector<double>>(bin, "inner_size", "bin.inner_size"));
  if (inner.size() != 2) return r.Error("bin.inner_size", "expected [x, y]");
  s.bin.inner_size = {inner[0], inner[1]};
  FITGRASP_JSON_GET(s.bin.wall_height, r.Get<double>(bin, "wall_height", "bin.wall_height"));
  FITGRASP_JSON_GET(s.bin.wall_thickness,
                    r.Get<double>(bin, "wall_thickness", "bin.wall_thickness"));
  FITGRASP_JSON_GET(s.bin.floor_thickness,
                    r.Get<double>(bin, "floor_thickness", "bin.floor_thickness"));
  FITGRASP_JSON_GET(s.bin.X_WB, r.Pose(bin.value("X_WB", json()), "bin.X_WB"));
  FITGRASP_JSON_GET(s.bin.mesh, r.Get<std::string>(bin, "mesh", "bin.mesh"));
  const json& objects = j.value("objects", json::array());
  for (size_t i = 0; i < objects.size(); ++i) {
    const std::string w = absl::StrCat("objects[", i, "]");
    SceneObject o;
    FITGRASP_JSON_GET(o.id, r.Get<int>(objects[i], "id", w + ".id"));
    FITGRASP_JSON_GET(o.name, r.Get<std::string>(objects[i], "name", w + ".name"));
    FITGRASP_JSON_GET(o.category, r.Get<std::string>(objects[i], "category", w + ".category"));
    FITGRASP_JSON_GET(o.library_id,
                      r.Get<std::string>(objects[i], "library_id", w + ".library_id"));
    FITGRASP_JSON_GET(o.mesh, r.Get<std::string>(objects[i], "mesh", w + ".mesh"));
    FITGRASP_JSON_GET(o.X_WO, r.Pose(objects[i].value("X_WO", json()), w + ".X_WO"));
    s.objects.push_back(std::move(o));
  }
  const json& cameras = j.value("cameras", json::array());
  for (size_t i = 0; i < cameras.size(); ++i) {
    const std::string w = absl::StrCat("cameras[", i, "]");
    CameraDescription c;
    FITGRASP_JSON_GET(c.name, r.Get<std::string>(cameras[i], "name", w + ".name"));
    FITGRASP_JSON_GET(c.width, r.Get<int>(cameras[i], "width", w + ".width"));
    FITGRASP_JSON_GET(c.height, r.Get<int>(cameras[i], "height", w + ".height"));
    FITGRASP_JSON_GET(c.fx, r.Get<double>(cameras[i], "fx", w + ".fx"));
    FITGRASP_JSON_GET(c.fy, r.Get<double>(cameras[i], "fy", w + ".fy"));
    FITGRASP_JSON_GET(c.cx, r.Get<double>(cameras[i], "cx", w + ".cx"));
    FITGRASP_JSON_GET(c.cy, r.Get<double>(cameras[i], "cy", w + ".cy"));
    FITGRASP_JSON_GET(c.X_WC, r.Pose(cameras[i].value("X_WC", json()), w + ".X_WC"));
    FITGRASP_JSON_GET(c.depth_png, r.Get<std::string>(cameras[i], "depth_png", w + ".depth_png"));
    FITGRASP_JSON_GET(c.depth_scale, r.Get<double>(cameras[i], "depth_scale", w + ".depth_scale"));
    if (c.width <= 0 || c.height <= 0 || !(c.fx > 0) || !(c.fy > 0)) {
      return r.Error(w, "width, height, fx and fy must be > 0");
    }
    s.cameras.push_back(std::move(c));
  }
  const json& cloud = j.value("cloud", json());
  FITGRASP_JSON_GET(s.cloud, r.Get<std::string>(cloud, "file", "cloud.file"));
  FITGRASP_JSON_GET(s.cloud_frame, r.Get<std::string>(cloud, "frame", "cloud.frame"));
  FITGRASP_JSON_GET(s.cloud_points, r.Get<int>(cloud, "points", "cloud.points"));
  if (!s.cameras.empty() && s.CloudCamera() == nullptr) {
    return r.Error("cloud.frame", "names no camera: '" + s.cloud_frame + "'");
  }
  return s;
}

}  // namespace fitgrasp
