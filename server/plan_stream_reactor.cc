#include "server/plan_stream_reactor.h"

#include <spdlog/spdlog.h>

#include <utility>

#include "proto/convert/convert.h"
#include "server/admission.h"
#include "server/grpc_status.h"

namespace fitgrasp::server {

PlanStreamReactor::PlanStreamReactor(ServiceContext* service, const v1::PlanRequest* request,
                                     CallInfo call)
    : service_(service), request_(request), call_(std::move(call)) {}

grpc::ServerWriteReactor<v1::PlanGraspsResponse>* PlanStreamReactor::Start(
    ServiceContext* service, grpc::CallbackServerContext* context, const v1::PlanRequest* request) {
  std::shared_ptr<PlanStreamReactor> reactor(
      new PlanStreamReactor(service, request, service->request_ids->Start(context)));
  reactor->self_ = reactor;
  const CallInfo& call = reactor->call_;
  std::lock_guard<std::mutex> lock(reactor->mu_);
  auto plan = service->runner->Prepare(*request, call.request_id, call.arrival, call.deadline);
  if (!plan.ok()) {
    spdlog::info("[{}] PlanGrasps refused: {}", call.request_id, plan.status().ToString());
    reactor->FinishNow(ToGrpcStatus(plan.status()));
    return reactor.get();
  }
  reactor->plan_ = *std::move(plan);
  if (grpc::Status admitted = Admit(service, "PlanGrasps", call, [reactor] { reactor->Run(); });
      !admitted.ok()) {
    reactor->FinishNow(admitted);
    return reactor.get();
  }
  reactor->admitted_ = true;
  return reactor.get();
}

void PlanStreamReactor::Run() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_) return;  // Cancelled while it waited in the queue.
    started_ = true;
  }
  service_->metrics->SetQueueDepth(static_cast<double>(service_->plan_pool->queued()));
  auto reply = service_->runner->Run(
      plan_, *request_, cancel_,
      [this](const GraspCandidate& grasp, int index, const std::string& gripper) {
        v1::PlanGraspsResponse message;
        convert::ToProto(grasp, index, gripper, message.mutable_candidate());
        Push(std::move(message));
      });
  PlannerReturned();
  if (!reply.ok()) {
    Complete(ToGrpcStatus(reply.status()));
    return;
  }
  v1::PlanGraspsResponse summary;
  convert::ToProto(*reply, summary.mutable_summary());
  Push(std::move(summary));
  Complete(grpc::Status::OK);
}

void PlanStreamReactor::PlannerReturned() {
  std::lock_guard<std::mutex> lock(mu_);
  planner_returned_ = true;
  if (!cancelled_at_) return;
  service_->metrics->ObserveCancelStop(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - *cancelled_at_).count());
}

void PlanStreamReactor::Push(v1::PlanGraspsResponse message) {
  std::unique_lock<std::mutex> lock(mu_);
  if (finished_ || cancel_.load()) return;
  if (writing_) {
    pending_.push_back(std::move(message));
    return;
  }
  writing_ = true;
  writing_message_ = std::move(message);
  lock.unlock();
  StartWrite(&writing_message_);
}

void PlanStreamReactor::OnWriteDone(bool ok) {
  std::unique_lock<std::mutex> lock(mu_);
  writing_ = false;
  if (!ok) {
    // The stream broke (client gone or call cancelled): nothing more will be written.
    cancel_.store(true);
    pending_.clear();
  } else {
    ++written_;
  }
  if (!pending_.empty() && !finished_) {
    writing_ = true;
    writing_message_ = std::move(pending_.front());
    pending_.pop_front();
    lock.unlock();
    StartWrite(&writing_message_);
    return;
  }
  if (complete_ && !finished_) FinishNow(final_status_);
}

void PlanStreamReactor::Complete(const grpc::Status& status) {
  std::lock_guard<std::mutex> lock(mu_);
  complete_ = true;
  final_status_ = cancel_.load() && status.ok()
                      ? grpc::Status(grpc::StatusCode::CANCELLED, "plan cancelled")
                      : status;
  if (!writing_ && pending_.empty() && !finished_) FinishNow(final_status_);
}

void PlanStreamReactor::OnCancel() {
  cancel_.store(true);
  std::lock_guard<std::mutex> lock(mu_);
  const std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now();
  reported_code_ = CancelledCode(call_, now);
  if (started_ && !planner_returned_ && !cancelled_at_) cancelled_at_ = now;
  pending_.clear();
  // A call still in the queue ends now; a running plan stops at its next batch and finishes.
  if (!started_ && !finished_) {
    FinishNow(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled while queued"));
  }
}

void PlanStreamReactor::FinishNow(const grpc::Status& status) {
  finished_ = true;
  if (reported_code_ == grpc::StatusCode::OK) reported_code_ = status.error_code();
  Finish(status);
}

void PlanStreamReactor::OnDone() {
  std::shared_ptr<PlanStreamReactor> self = std::move(self_);  // Freed at return, or by the task.
  std::lock_guard<std::mutex> lock(mu_);
  service_->metrics->RpcFinished("PlanGrasps", reported_code_);
  if (admitted_) {
    service_->metrics->AddInFlight(-1);
    spdlog::debug("[{}] PlanGrasps done: {} ({} messages written)", call_.request_id,
                  StatusCodeName(reported_code_), written_);
  }
}

}  // namespace fitgrasp::server
