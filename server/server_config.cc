#include "server/server_config.h"

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>
#include <variant>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include <yaml-cpp/yaml.h>

#include "core/common/data_path.h"
#include "core/common/status_macros.h"

namespace fitgrasp::server {
namespace {

// One config key and where its value goes.
struct Field {
  const char* key;
  std::variant<int*, int64_t*, uint64_t*, double*, std::string*> target;
};

// Reads typed values from a YAML mapping with errors "source:line: key 'a.b': ...".
class ConfigReader {
 public:
  explicit ConfigReader(std::string source) : source_(std::move(source)) {}

  absl::Status Error(const YAML::Node& node, const std::string& key,
                     const std::string& what) const {
    const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
    return absl::InvalidArgumentError(absl::StrCat(source_, line > 0 ? absl::StrCat(":", line) : "",
                                                   ": key '", key, "': ", what));
  }

  // Fails on keys of `map` that are not in `names`.
  absl::Status CheckKeys(const YAML::Node& map, const std::string& prefix,
                         const std::set<std::string>& names) const {
    if (!map.IsMap())
      return Error(map, prefix.empty() ? "(top level)" : prefix, "expected a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (names.count(key) == 0) {
        return Error(kv.first, Join(prefix, key),
                     absl::StrCat("unknown key (known: ", absl::StrJoin(names, ", "), ")"));
      }
    }
    return absl::OkStatus();
  }

  template <typename T>
  absl::Status Read(const YAML::Node& map, const char* key, const std::string& prefix,
                    T* value) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined() || node.IsNull()) return absl::OkStatus();
    if (!node.IsScalar()) return Error(node, Join(prefix, key), "expected a single value");
    try {
      *value = node.as<T>();
    } catch (const YAML::Exception&) {
      return Error(node, Join(prefix, key),
                   absl::StrCat("'", node.Scalar(), "' is not a valid ", TypeName<T>()));
    }
    return absl::OkStatus();
  }

  // Reads the keys `fields` names from the sub-mapping `section` of `map` (absent: nothing is
  // read); any other key there is an error that lists the known ones.
  absl::Status ReadSection(const YAML::Node& map, const char* section,
                           std::initializer_list<Field> fields) const {
    const YAML::Node node = map[section];
    if (!node.IsDefined() || node.IsNull()) return absl::OkStatus();
    std::set<std::string> names;
    for (const Field& f : fields) names.insert(f.key);
    FITGRASP_RETURN_IF_ERROR(CheckKeys(node, section, names));
    for (const Field& f : fields) {
      FITGRASP_RETURN_IF_ERROR(
          std::visit([&](auto* value) { return Read(node, f.key, section, value); }, f.target));
    }
    return absl::OkStatus();
  }

 private:
  static std::string Join(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : absl::StrCat(prefix, ".", key);
  }
  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, std::string>) return "string";
    if constexpr (std::is_same_v<T, double>) return "number";
    if constexpr (std::is_same_v<T, bool>) return "boolean";
    return "integer";
  }

  std::string source_;
};

absl::Status Range(bool ok, const std::string& key, const std::string& what) {
  if (ok) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat("config key '", key, "' ", what));
}

bool ValidListen(const std::string& address) {
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= address.size()) return false;
  const std::string port = address.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5) return false;
  return std::stoi(port) <= 65535;
}

}  // namespace

absl::Status Validate(const ServerConfig& c) {
  FITGRASP_RETURN_IF_ERROR(Range(ValidListen(c.listen), "listen",
                                 absl::StrCat("must be host:port, got '", c.listen, "'")));
  FITGRASP_RETURN_IF_ERROR(
      Range(c.metrics_listen.empty() || ValidListen(c.metrics_listen), "metrics.listen",
            absl::StrCat("must be host:port or empty, got '", c.metrics_listen, "'")));
  FITGRASP_RETURN_IF_ERROR(Range(c.pool.concurrent_plans >= 1 && c.pool.concurrent_plans <= 256,
                                 "pool.concurrent_plans", "must be in [1, 256]"));
  FITGRASP_RETURN_IF_ERROR(Range(c.pool.queue_depth >= 1 && c.pool.queue_depth <= 10000,
                                 "pool.queue_depth", "must be in [1, 10000]"));
  FITGRASP_RETURN_IF_ERROR(Range(c.pool.isf_threads >= 0 && c.pool.isf_threads <= 1024,
                                 "pool.isf_threads", "must be in [0, 1024] (0 = all cores)"));
  const LimitOptions& l = c.limits;
  FITGRASP_RETURN_IF_ERROR(Range(l.max_cloud_points >= 10 && l.max_cloud_points <= 50'000'000,
                                 "limits.max_cloud_points", "must be in [10, 50000000]"));
  const int64_t needed = 12ll * l.max_cloud_points + (64 << 10);
  FITGRASP_RETURN_IF_ERROR(
      Range(l.max_receive_message_bytes >= needed &&
                l.max_receive_message_bytes <= std::numeric_limits<int32_t>::max(),
            "limits.max_receive_message_bytes",
            absl::StrCat("must hold limits.max_cloud_points x 12 bytes + 64 KiB (", needed,
                         ") and fit in 2 GiB, got ", l.max_receive_message_bytes)));
  FITGRASP_RETURN_IF_ERROR(Range(l.max_grasps >= 1, "limits.max_grasps", "must be >= 1"));
  FITGRASP_RETURN_IF_ERROR(Range(l.max_isf_runs >= 1, "limits.max_isf_runs", "must be >= 1"));
  FITGRASP_RETURN_IF_ERROR(
      Range(l.max_time_budget_s > 0.0, "limits.max_time_budget_s", "must be > 0"));
  FITGRASP_RETURN_IF_ERROR(
      Range(l.max_registered_grippers >= 0, "limits.max_registered_grippers", "must be >= 0"));
  FITGRASP_RETURN_IF_ERROR(Range(l.max_tool_set >= 1 && l.max_tool_set <= 64, "limits.max_tool_set",
                                 "must be in [1, 64]"));
  const PlannerDefaults& p = c.planner;
  FITGRASP_RETURN_IF_ERROR(Range(p.max_grasps >= 1 && p.max_grasps <= l.max_grasps,
                                 "planner.max_grasps", "must be in [1, limits.max_grasps]"));
  FITGRASP_RETURN_IF_ERROR(Range(p.max_isf_runs >= 1 && p.max_isf_runs <= l.max_isf_runs,
                                 "planner.max_isf_runs", "must be in [1, limits.max_isf_runs]"));
  FITGRASP_RETURN_IF_ERROR(Range(p.time_budget_s > 0.0 && p.time_budget_s <= l.max_time_budget_s,
                                 "planner.time_budget_s",
                                 "must be in (0, limits.max_time_budget_s]"));
  FITGRASP_RETURN_IF_ERROR(Range(p.explorer != ExplorerChoice::kServerDefault, "planner.explorer",
                                 "must be baseline, rcnn or auto"));
  FITGRASP_RETURN_IF_ERROR(Range(c.detector_model.empty(), "detector.model",
                                 "must be empty: this build of fitgrasp-server has no detector"));
  FITGRASP_RETURN_IF_ERROR(Range(p.explorer != ExplorerChoice::kRcnn, "planner.explorer",
                                 "is rcnn but no detector model is configured"));
  const KeepaliveOptions& k = c.keepalive;
  FITGRASP_RETURN_IF_ERROR(
      Range(k.time_ms >= 1000 && k.timeout_ms >= 100 && k.min_client_ping_interval_ms >= 0 &&
                k.max_ping_strikes >= 0 && k.max_connection_age_ms >= 0 &&
                k.max_connection_age_grace_ms >= 0,
            "keepalive", "needs time_ms >= 1000, timeout_ms >= 100 and the rest >= 0"));
  FITGRASP_RETURN_IF_ERROR(Range(c.drain.health_grace_s >= 0.0 && c.drain.health_grace_s <= 600,
                                 "drain.health_grace_s", "must be in [0, 600]"));
  FITGRASP_RETURN_IF_ERROR(Range(c.drain.timeout_s >= 0.0 && c.drain.timeout_s <= 3600,
                                 "drain.timeout_s", "must be in [0, 3600]"));
  static const std::set<std::string> kLevels = {"trace", "debug",    "info", "warn",
                                                "error", "critical", "off"};
  FITGRASP_RETURN_IF_ERROR(Range(
      kLevels.count(c.log_level) > 0, "logging.level",
      absl::StrCat("must be one of ", absl::StrJoin(kLevels, ", "), ", got '", c.log_level, "'")));
  return absl::OkStatus();
}

absl::StatusOr<ServerConfig> ParseServerConfig(const std::string& yaml_text,
                                               const std::string& source,
                                               const std::string& config_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ":", e.mark.line + 1, ": YAML syntax: ", e.msg));
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  const ConfigReader r(source);
  ServerConfig c;
  std::string explorer(ExplorerChoiceName(c.planner.explorer));
  try {
    FITGRASP_RETURN_IF_ERROR(
        r.CheckKeys(root, "",
                    {"listen", "metrics", "pool", "limits", "planner", "grippers", "detector",
                     "keepalive", "drain", "logging"}));
    FITGRASP_RETURN_IF_ERROR(r.Read(root, "listen", "", &c.listen));
    LimitOptions& l = c.limits;
    KeepaliveOptions& k = c.keepalive;
    FITGRASP_RETURN_IF_ERROR(r.ReadSection(root, "metrics", {{"listen", &c.metrics_listen}}));
    FITGRASP_RETURN_IF_ERROR(r.ReadSection(root, "pool",
                                           {{"concurrent_plans", &c.pool.concurrent_plans},
                                            {"queue_depth", &c.pool.queue_depth},
                                            {"isf_threads", &c.pool.isf_threads}}));
    FITGRASP_RETURN_IF_ERROR(
        r.ReadSection(root, "limits",
                      {{"max_cloud_points", &l.max_cloud_points},
                       {"max_receive_message_bytes", &l.max_receive_message_bytes},
                       {"max_grasps", &l.max_grasps},
                       {"max_isf_runs", &l.max_isf_runs},
                       {"max_time_budget_s", &l.max_time_budget_s},
                       {"max_registered_grippers", &l.max_registered_grippers},
                       {"max_tool_set", &l.max_tool_set}}));
    FITGRASP_RETURN_IF_ERROR(r.ReadSection(root, "planner",
                                           {{"max_grasps", &c.planner.max_grasps},
                                            {"max_isf_runs", &c.planner.max_isf_runs},
                                            {"time_budget_s", &c.planner.time_budget_s},
                                            {"seed", &c.planner.seed},
                                            {"explorer", &explorer}}));
    FITGRASP_RETURN_IF_ERROR(r.ReadSection(
        root, "grippers", {{"folder", &c.gripper_folder}, {"default", &c.default_gripper}}));
    FITGRASP_RETURN_IF_ERROR(r.ReadSection(root, "detector", {{"model", &c.detector_model}}));
    FITGRASP_RETURN_IF_ERROR(
        r.ReadSection(root, "keepalive",
                      {{"time_ms", &k.time_ms},
                       {"timeout_ms", &k.timeout_ms},
                       {"min_client_ping_interval_ms", &k.min_client_ping_interval_ms},
                       {"max_ping_strikes", &k.max_ping_strikes},
                       {"max_connection_age_ms", &k.max_connection_age_ms},
                       {"max_connection_age_grace_ms", &k.max_connection_age_grace_ms}}));
    FITGRASP_RETURN_IF_ERROR(r.ReadSection(
        root, "drain",
        {{"health_grace_s", &c.drain.health_grace_s}, {"timeout_s", &c.drain.timeout_s}}));
    FITGRASP_RETURN_IF_ERROR(r.ReadSection(root, "logging", {{"level", &c.log_level}}));
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(source, ":", e.mark.line + 1, ": ", e.msg));
  }
  const std::optional<ExplorerChoice> choice = ParseExplorerChoice(explorer);
  if (!choice || *choice == ExplorerChoice::kServerDefault) {
    return absl::InvalidArgumentError(absl::StrCat(
        source, ": key 'planner.explorer': must be baseline, rcnn or auto, got '", explorer, "'"));
  }
  c.planner.explorer = *choice;
  const std::filesystem::path folder(c.gripper_folder);
  if (!c.gripper_folder.empty() && folder.is_relative()) {
    std::error_code ec;
    const std::filesystem::path beside = std::filesystem::path(config_dir) / folder;
    c.gripper_folder =
        std::filesystem::is_directory(beside, ec) ? beside.string() : DataPath(c.gripper_folder);
  }
  if (absl::Status valid = Validate(c); !valid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": ", valid.message()));
  }
  return c;
}

absl::StatusOr<ServerConfig> LoadServerConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("config file not found: '", path, "'"));
  std::stringstream text;
  text << in.rdbuf();
  return ParseServerConfig(text.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace fitgrasp::server
