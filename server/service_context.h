#pragma once

#include "core/common/thread_pool.h"
#include "proto/convert/service_types.h"
#include "server/call_info.h"
#include "server/health_reporter.h"
#include "server/model_registry.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"

namespace fitgrasp::server {

/// What the service's handlers and reactors share. Every pointer is non-owning and outlives
/// every call (GraspServer owns them and joins the plan pool before destroying them).
struct ServiceContext {
  ModelRegistry* models = nullptr;
  const PlanRunner* runner = nullptr;
  /// Plan threads with the bounded queue: admission control for plans and registrations.
  ThreadPool* plan_pool = nullptr;
  ServiceMetrics* metrics = nullptr;
  HealthReporter* health = nullptr;
  RequestIds* request_ids = nullptr;
  /// Versions and limits; the grippers and models are read from `models` at each call.
  ServerInfo info = {};
};

}  // namespace fitgrasp::server
