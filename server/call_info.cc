#include "server/call_info.h"

#include <random>

#include "absl/strings/str_format.h"

namespace fitgrasp::server {
namespace {

bool Printable(std::string_view id) {
  if (id.empty() || id.size() > 64) return false;
  for (const char c : id) {
    if (c < 0x21 || c > 0x7e) return false;
  }
  return true;
}

}  // namespace

grpc::StatusCode CancelledCode(const CallInfo& call, std::chrono::steady_clock::time_point now) {
  const bool deadline_passed = call.deadline && now + kDeadlineSlack >= *call.deadline;
  return deadline_passed ? grpc::StatusCode::DEADLINE_EXCEEDED : grpc::StatusCode::CANCELLED;
}

RequestIds::RequestIds() {
  std::random_device device;
  prefix_ = absl::StrFormat("%08x", device());
}

CallInfo RequestIds::Start(grpc::CallbackServerContext* context) {
  CallInfo call;
  call.arrival = std::chrono::steady_clock::now();
  const auto& metadata = context->client_metadata();
  const auto it = metadata.find("x-request-id");
  const std::string_view client_id = it == metadata.end()
                                         ? std::string_view()
                                         : std::string_view(it->second.data(), it->second.size());
  call.request_id = Printable(client_id) ? std::string(client_id)
                                         : absl::StrFormat("%s-%d", prefix_, next_.fetch_add(1));
  const auto remaining = context->deadline() - std::chrono::system_clock::now();
  // gRPC reports "no deadline" as a time far in the future.
  if (remaining < std::chrono::hours(24 * 365)) {
    call.deadline =
        call.arrival + std::chrono::duration_cast<std::chrono::steady_clock::duration>(remaining);
  }
  context->AddTrailingMetadata("x-request-id", call.request_id);
  return call;
}

}  // namespace fitgrasp::server
