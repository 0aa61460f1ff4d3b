#include "server/admission.h"

#include <spdlog/spdlog.h>

#include <string>
#include <utility>

#include "absl/strings/str_cat.h"

namespace fitgrasp::server {

grpc::Status Admit(ServiceContext* service, const char* method, const CallInfo& call,
                   std::function<void()> task) {
  if (!service->plan_pool->TrySubmit(std::move(task))) {
    const ServerLimits& limits = service->info.limits;
    const std::string message =
        absl::StrCat("plan queue is full (", limits.queue_depth, " waiting, ",
                     limits.concurrent_plans, " running); retry later");
    spdlog::warn("[{}] {} refused: {}", call.request_id, method, message);
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, message};
  }
  service->metrics->AddInFlight(1);
  service->metrics->SetQueueDepth(static_cast<double>(service->plan_pool->queued()));
  return grpc::Status::OK;
}

}  // namespace fitgrasp::server
