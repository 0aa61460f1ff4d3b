#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include <grpcpp/server_context.h>
#include <grpcpp/support/server_callback.h>

#include "fitgrasp/v1/grasp_planner_service.pb.h"
#include "server/call_info.h"
#include "server/plan_runner.h"
#include "server/service_context.h"

namespace fitgrasp::server {

/// One PlanGrasps call (gRPC callback API, gRFC L67). The planner runs on the plan pool; each
/// grasp it accepts is queued here and written as soon as the previous write is done (at most
/// one write outstanding), then the summary, then Finish, exactly once.
///
/// Admission happens in Start: a bad request or a full plan queue finishes the call at once.
/// Cancellation (client cancel, deadline, server shutdown) sets the planner's cancel flag in
/// OnCancel; a call still waiting in the queue finishes right there. Reactions only take a short
/// lock, never wait. The pool task holds a shared_ptr, so it never touches a freed reactor; the
/// reactor's own reference is dropped in OnDone.
class PlanStreamReactor final : public grpc::ServerWriteReactor<v1::PlanGraspsResponse> {
 public:
  /// Admits or refuses the call; gRPC owns the returned reactor until OnDone.
  static grpc::ServerWriteReactor<v1::PlanGraspsResponse>* Start(
      ServiceContext* service, grpc::CallbackServerContext* context,
      const v1::PlanRequest* request);

  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

 private:
  PlanStreamReactor(ServiceContext* service, const v1::PlanRequest* request, CallInfo call);

  // Runs on a plan thread.
  void Run();
  // The planner returned: records how long it ran on after OnCancel, if it was cancelled.
  void PlannerReturned();
  // Queues `message`, or writes it now when no write is outstanding.
  void Push(v1::PlanGraspsResponse message);
  // Finishes with `status` once the queued messages are written.
  void Complete(const grpc::Status& status);
  // Finishes now; mu_ held, Finish not called yet.
  void FinishNow(const grpc::Status& status);

  ServiceContext* const service_;
  const v1::PlanRequest* const request_;  // gRPC's, valid until OnDone.
  const CallInfo call_;
  PreparedPlan plan_;
  std::atomic<bool> cancel_{false};
  bool admitted_ = false;                    // Set in Start before any reaction can run.
  std::shared_ptr<PlanStreamReactor> self_;  // Keeps the reactor alive until OnDone.

  // std::mutex rather than absl::Mutex: Debian's Abseil is built without ThreadSanitizer
  // annotations, so TSan could not see absl::Mutex. Everything below is guarded by mu_ except
  // writing_message_, which belongs to whoever set writing_.
  std::mutex mu_;
  std::deque<v1::PlanGraspsResponse> pending_;
  v1::PlanGraspsResponse writing_message_;  // Owned by the one outstanding write.
  bool writing_ = false;
  bool started_ = false;   // The pool task began.
  bool complete_ = false;  // The planner returned.
  bool finished_ = false;  // Finish was called.
  bool planner_returned_ = false;
  std::optional<std::chrono::steady_clock::time_point> cancelled_at_;  // OnCancel while planning.
  grpc::Status final_status_;
  grpc::StatusCode reported_code_ = grpc::StatusCode::OK;
  int written_ = 0;
};

}  // namespace fitgrasp::server
