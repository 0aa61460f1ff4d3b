#include "server/grasp_server.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "absl/strings/str_cat.h"
#include <google/protobuf/stubs/common.h>
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include "core/common/status_macros.h"

#ifndef FITGRASP_VERSION
#define FITGRASP_VERSION "unknown"
#endif

namespace fitgrasp::server {
namespace {

ServerLimits Limits(const ServerConfig& c, int isf_threads) {
  return {.max_cloud_points = c.limits.max_cloud_points,
          .max_receive_message_bytes = c.limits.max_receive_message_bytes,
          .max_grasps = c.limits.max_grasps,
          .max_isf_runs = c.limits.max_isf_runs,
          .max_time_budget_s = c.limits.max_time_budget_s,
          .max_registered_grippers = c.limits.max_registered_grippers,
          .concurrent_plans = c.pool.concurrent_plans,
          .queue_depth = c.pool.queue_depth,
          .isf_threads = isf_threads,
          .max_tool_set = c.limits.max_tool_set};
}

void AddKeepalive(const KeepaliveOptions& k, grpc::ServerBuilder* builder) {
  builder->AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, k.time_ms);
  builder->AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, k.timeout_ms);
  // Clients may keep idle connections alive with pings (the fitgrasp client does).
  builder->AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder->AddChannelArgument(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  builder->AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS,
                              k.min_client_ping_interval_ms);
  builder->AddChannelArgument(GRPC_ARG_HTTP2_MAX_PING_STRIKES, k.max_ping_strikes);
  if (k.max_connection_age_ms > 0) {
    builder->AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS, k.max_connection_age_ms);
    builder->AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS,
                                k.max_connection_age_grace_ms);
  }
}

}  // namespace

GraspServer::GraspServer(const ServerConfig& config) : config_(config) {}

absl::StatusOr<std::unique_ptr<GraspServer>> GraspServer::Start(const ServerConfig& config) {
  FITGRASP_RETURN_IF_ERROR(Validate(config));
  std::unique_ptr<GraspServer> s(new GraspServer(config));
  FITGRASP_ASSIGN_OR_RETURN(s->metrics_, ServiceMetrics::Create(config.metrics_listen));
  s->models_ = std::make_unique<ModelRegistry>(
      ModelRegistryOptions{.default_gripper = config.default_gripper,
                           .max_registered_grippers = config.limits.max_registered_grippers});
  const int isf_threads = config.pool.isf_threads > 0
                              ? config.pool.isf_threads
                              : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  s->isf_pool_ = std::make_unique<ThreadPool>(isf_threads);
  s->runner_ = std::make_unique<PlanRunner>(s->models_.get(), s->isf_pool_.get(), s->metrics_.get(),
                                            config.planner, config.limits);
  s->plan_pool_ = std::make_unique<ThreadPool>(config.pool.concurrent_plans,
                                               static_cast<size_t>(config.pool.queue_depth));
  s->context_ = ServiceContext{
      .models = s->models_.get(),
      .runner = s->runner_.get(),
      .plan_pool = s->plan_pool_.get(),
      .metrics = s->metrics_.get(),
      .health = &s->health_,
      .request_ids = &s->request_ids_,
      .info = {
          .server_version = FITGRASP_VERSION,
          .api_version = "fitgrasp.v1",
          .grpc_version = grpc::Version(),
          .protobuf_version = google::protobuf::internal::VersionString(GOOGLE_PROTOBUF_VERSION),
          .limits = Limits(config, isf_threads),
          .planner_options = ListPlannerOverrides()}};
  s->service_ = std::make_unique<GraspPlannerService>(&s->context_);

  grpc::EnableDefaultHealthCheckService(true);
  // Referencing the plugin keeps libgrpc++_reflection linked under --as-needed (without it the
  // server answers reflection with UNIMPLEMENTED).
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.AddListeningPort(config.listen, grpc::InsecureServerCredentials(), &s->port_);
  builder.RegisterService(s->service_.get());
  builder.SetMaxReceiveMessageSize(static_cast<int>(config.limits.max_receive_message_bytes));
  AddKeepalive(config.keepalive, &builder);
  // Let a client send a whole cloud without waiting for HTTP/2 window updates (the default
  // 64 KiB stream window costs round trips per megabyte; the receive limit still applies).
  builder.AddChannelArgument(GRPC_ARG_HTTP2_STREAM_LOOKAHEAD_BYTES,
                             static_cast<int>(config.limits.max_receive_message_bytes));
  // No SO_REUSEPORT: a second server on the same port fails to start instead of sharing it.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  s->server_ = builder.BuildAndStart();
  if (s->server_ == nullptr || s->port_ == 0) {
    s->config_.drain.health_grace_s = 0.0;
    return absl::UnavailableError(
        absl::StrCat("cannot listen on '", config.listen, "' (listen): address in use or invalid"));
  }
  s->health_.Attach(s->server_->GetHealthCheckService());
  spdlog::info(
      "fitgrasp-server {} listening on port {} (metrics port {}); {} plan threads, "
      "queue depth {}, {} ISF threads",
      FITGRASP_VERSION, s->port_, s->metrics_->port(), config.pool.concurrent_plans,
      config.pool.queue_depth, isf_threads);

  if (absl::Status loaded = s->models_->LoadFolder(config.gripper_folder); !loaded.ok()) {
    s->config_.drain.health_grace_s = 0.0;
    return loaded;
  }
  for (const GripperInfo& g : s->models_->List()) {
    spdlog::info("gripper '{}'{} from {} (sha256 {})", g.name, g.is_default ? " (default)" : "",
                 g.source, g.sha256);
  }
  s->health_.SetPlannerReady(s->models_->num_grippers() > 0);
  if (s->models_->num_grippers() == 0) {
    spdlog::warn("no gripper loaded from '{}': {} stays NOT_SERVING until RegisterGripper",
                 config.gripper_folder, HealthReporter::kPlannerService);
  }
  return s;
}

GraspServer::~GraspServer() { Drain(); }

void GraspServer::Drain() {
  if (drained_) return;
  drained_ = true;
  if (server_ != nullptr) {
    spdlog::info("draining: health NOT_SERVING, {:.1f} s grace, then up to {:.1f} s for calls",
                 config_.drain.health_grace_s, config_.drain.timeout_s);
    health_.Drain();
    std::this_thread::sleep_for(std::chrono::duration<double>(config_.drain.health_grace_s));
    server_->Shutdown(std::chrono::system_clock::now() +
                      std::chrono::duration_cast<std::chrono::system_clock::duration>(
                          std::chrono::duration<double>(config_.drain.timeout_s)));
    server_->Wait();
  }
  plan_pool_.reset();  // Joins: tasks of calls already finished return at once.
  spdlog::info("drained");
}

}  // namespace fitgrasp::server
