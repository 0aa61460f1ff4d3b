#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <grpcpp/server_context.h>
#include <grpcpp/support/status_code_enum.h>

namespace fitgrasp::server {

/// What every call of the service starts with.
struct CallInfo {
  std::string request_id = {};
  std::chrono::steady_clock::time_point arrival = {};
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< The client's, if any.
};

/// How long before its deadline a cancelled call still counts as DEADLINE_EXCEEDED: the
/// client's timer starts before the server's (by the request's transit time), so the client's
/// cancellation usually arrives just before the server's own deadline fires.
inline constexpr std::chrono::milliseconds kDeadlineSlack{100};

/// The code a call cancelled at `now` is reported under (metrics, logs): DEADLINE_EXCEEDED when
/// `now` is at most kDeadlineSlack before the call's deadline or after it, else CANCELLED.
grpc::StatusCode CancelledCode(const CallInfo& call, std::chrono::steady_clock::time_point now);

/// Makes request ids: the client's `x-request-id` metadata when it is 1-64 printable characters,
/// else "<8 hex digits of this process>-<sequence>". Thread-safe.
class RequestIds {
 public:
  RequestIds();
  /// Reads the call's id and deadline, and echoes the id as `x-request-id` trailing metadata.
  CallInfo Start(grpc::CallbackServerContext* context);

 private:
  std::string prefix_;
  std::atomic<uint64_t> next_{1};
};

}  // namespace fitgrasp::server
