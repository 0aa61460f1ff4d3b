#pragma once

#include <functional>

#include <grpcpp/support/status.h>

#include "server/call_info.h"
#include "server/service_context.h"

namespace fitgrasp::server {

/// Admission control of the calls whose work runs on the plan pool (PlanGrasps, Plan,
/// RegisterGripper): submits `task` to the pool's bounded queue and returns OK, updating the
/// in-flight and queue-depth metrics; or, when the queue is full, logs the refusal and returns
/// the RESOURCE_EXHAUSTED status to finish the call with at once. `method` names the call in the
/// log line.
grpc::Status Admit(ServiceContext* service, const char* method, const CallInfo& call,
                   std::function<void()> task);

}  // namespace fitgrasp::server
