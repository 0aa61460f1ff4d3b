#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <grpcpp/server_context.h>
#include <grpcpp/support/server_callback.h>

#include "server/call_info.h"
#include "server/service_context.h"

namespace fitgrasp::server {

/// A unary call whose work runs on the plan pool (Plan, RegisterGripper): admitted or refused
/// with RESOURCE_EXHAUSTED at once, finished exactly once, cancellation forwarded to the work
/// (and a call still queued finishes in OnCancel). Same ownership rules as PlanStreamReactor.
class PooledUnaryReactor final : public grpc::ServerUnaryReactor {
 public:
  /// The work fills the response and returns the call's status; `cancel` turns true when the
  /// call is cancelled. It runs on a plan thread.
  using Work = std::function<grpc::Status(const std::atomic<bool>& cancel)>;

  /// Submits `work`; gRPC owns the returned reactor until OnDone. `method` names it in metrics.
  static grpc::ServerUnaryReactor* Start(ServiceContext* service, const char* method,
                                         const CallInfo& call, Work work);

  void OnCancel() override;
  void OnDone() override;

 private:
  PooledUnaryReactor(ServiceContext* service, const char* method, CallInfo call, Work work);
  void Run();
  void FinishNow(const grpc::Status& status);  // mu_ held, Finish not called yet.

  ServiceContext* const service_;
  const char* const method_;
  const CallInfo call_;
  Work work_;
  std::atomic<bool> cancel_{false};
  std::shared_ptr<PooledUnaryReactor> self_;  // Keeps the reactor alive until OnDone.

  std::mutex mu_;  // Guards the members below (std::mutex: see PlanStreamReactor).
  bool admitted_ = false;
  bool started_ = false;
  bool finished_ = false;
  bool work_returned_ = false;
  std::optional<std::chrono::steady_clock::time_point> cancelled_at_;  // OnCancel while working.
  grpc::StatusCode reported_code_ = grpc::StatusCode::OK;
};

}  // namespace fitgrasp::server
