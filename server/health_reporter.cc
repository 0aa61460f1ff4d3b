#include "server/health_reporter.h"

namespace fitgrasp::server {

void HealthReporter::Attach(grpc::HealthCheckServiceInterface* health) {
  std::lock_guard<std::mutex> lock(mu_);
  health_ = health;
  if (health_ == nullptr || draining_) return;
  health_->SetServingStatus("", true);
  health_->SetServingStatus(kPlannerService, ready_);
}

void HealthReporter::SetPlannerReady(bool ready) {
  std::lock_guard<std::mutex> lock(mu_);
  ready_ = ready;
  if (health_ != nullptr && !draining_) health_->SetServingStatus(kPlannerService, ready);
}

void HealthReporter::Drain() {
  std::lock_guard<std::mutex> lock(mu_);
  draining_ = true;
  if (health_ != nullptr) health_->Shutdown();
}

}  // namespace fitgrasp::server
