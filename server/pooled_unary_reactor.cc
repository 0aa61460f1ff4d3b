#include "server/pooled_unary_reactor.h"

#include <utility>

#include "server/admission.h"

namespace fitgrasp::server {

PooledUnaryReactor::PooledUnaryReactor(ServiceContext* service, const char* method, CallInfo call,
                                       Work work)
    : service_(service), method_(method), call_(std::move(call)), work_(std::move(work)) {}

grpc::ServerUnaryReactor* PooledUnaryReactor::Start(ServiceContext* service, const char* method,
                                                    const CallInfo& call, Work work) {
  std::shared_ptr<PooledUnaryReactor> reactor(
      new PooledUnaryReactor(service, method, call, std::move(work)));
  reactor->self_ = reactor;
  std::lock_guard<std::mutex> lock(reactor->mu_);
  if (grpc::Status admitted = Admit(service, method, call, [reactor] { reactor->Run(); });
      !admitted.ok()) {
    reactor->FinishNow(admitted);
    return reactor.get();
  }
  reactor->admitted_ = true;
  return reactor.get();
}

void PooledUnaryReactor::Run() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_) return;  // Cancelled while it waited in the queue.
    started_ = true;
  }
  service_->metrics->SetQueueDepth(static_cast<double>(service_->plan_pool->queued()));
  const grpc::Status status = work_(cancel_);
  std::lock_guard<std::mutex> lock(mu_);
  work_returned_ = true;
  if (cancelled_at_) {
    service_->metrics->ObserveCancelStop(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - *cancelled_at_).count());
  }
  if (!finished_) FinishNow(status);
}

void PooledUnaryReactor::OnCancel() {
  cancel_.store(true);
  std::lock_guard<std::mutex> lock(mu_);
  const std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now();
  reported_code_ = CancelledCode(call_, now);
  if (started_ && !work_returned_ && !cancelled_at_) cancelled_at_ = now;
  if (!started_ && !finished_) {
    FinishNow(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled while queued"));
  }
}

void PooledUnaryReactor::FinishNow(const grpc::Status& status) {
  finished_ = true;
  if (reported_code_ == grpc::StatusCode::OK) reported_code_ = status.error_code();
  Finish(status);
}

void PooledUnaryReactor::OnDone() {
  std::shared_ptr<PooledUnaryReactor> self = std::move(self_);  // Freed at return, or by the task.
  std::lock_guard<std::mutex> lock(mu_);
  service_->metrics->RpcFinished(method_, reported_code_);
  if (admitted_) service_->metrics->AddInFlight(-1);
}

}  // namespace fitgrasp::server
