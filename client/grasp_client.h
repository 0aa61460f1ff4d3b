#pragma once

// A thin C++ client of fitgrasp-server (fitgrasp.v1.GraspPlanner) returning plain value types:
// core's GraspCandidate and PlanResult, and proto/convert/service_types.h. docs/service.md.
//
//   auto client = fitgrasp::client::GraspClient::Create({.target = "127.0.0.1:50051"}).value();
//   auto reply = client->PlanGrasps({.cloud = cloud}, [](const fitgrasp::GraspCandidate& g) {
//     std::printf("width %.1f mm, score %.3f\n", g.width * 1e3, g.score);
//   });
//
// Tool sets: a request with `tool_set = {"default", "pin"}` plans with both grippers and ranks
// their grasps in one list; each grasp's GraspCandidate::tool is the position of its gripper in
// the request's tool_set, and PlanReply::tools names them (reply.tools[g.tool]). A one-gripper
// plan has tool 0 and tools = {its gripper}.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>
#include <grpcpp/support/sync_stream.h>

#include "core/planning/grasp_candidate.h"
#include "fitgrasp/v1/grasp_planner_service.grpc.pb.h"
#include "proto/convert/service_types.h"

namespace fitgrasp::client {

/// How the client connects. Keepalive matches fitgrasp-server's policy (it accepts client pings
/// 10 s apart and drops connections whose pings go unanswered).
struct ClientOptions {
  /// gRPC target: "host:port", "dns:///host:port" (several addresses: see round_robin), ...
  std::string target = "127.0.0.1:50051";
  double timeout_s = 60.0;            ///< Default deadline of each call, seconds (> 0).
  int keepalive_time_ms = 20'000;     ///< Ping an idle connection this often (>= 10'000).
  int keepalive_timeout_ms = 10'000;  ///< Drop the connection when a ping is unanswered this long.
  int max_send_message_bytes = 64 << 20;     ///< Largest request (a cloud of ~2.7 M points).
  int max_receive_message_bytes = 16 << 20;  ///< Largest reply.
  /// Attempts of a call that fails with UNAVAILABLE before the server answered anything
  /// (1 = no retry), 1..5. No other code is retried: RESOURCE_EXHAUSTED means "busy, go
  /// elsewhere or later" and is the caller's decision.
  int max_attempts = 3;
  double initial_backoff_s = 0.1;  ///< Retry backoff, seconds, doubling up to max_backoff_s.
  double max_backoff_s = 1.0;
  /// Wait (within the deadline) for the server to become reachable instead of failing at once
  /// with UNAVAILABLE.
  bool wait_for_ready = false;
  /// Spread calls over every address the target resolves to (headless Kubernetes services).
  bool round_robin = false;
};

/// kInvalidArgument naming the bad field.
absl::Status Validate(const ClientOptions& options);

/// Per-call settings.
struct CallOptions {
  std::optional<double> timeout_s = std::nullopt;  ///< Unset = ClientOptions.timeout_s.
  std::string request_id = {};  ///< Sent as x-request-id (1-64 printable characters); empty = none.
};

/// An ongoing PlanGrasps call, read like an iterator. Not thread-safe, except Cancel.
class PlanStream {
 public:
  ~PlanStream();
  PlanStream(const PlanStream&) = delete;
  PlanStream& operator=(const PlanStream&) = delete;

  /// Waits for the next grasp (found order, rank -1, tool its gripper's position in the
  /// request's tool_set); nullopt once the stream has ended.
  std::optional<GraspCandidate> Next();
  /// Reads to the end and returns the reply (grasps ranked best first) or the call's status
  /// (the server's code and message; kInvalidArgument when the server sent a grasp of a gripper
  /// outside the tool set). Call once.
  absl::StatusOr<PlanReply> Finish();
  /// Cancels the call (from any thread); the server stops planning within one ISF batch.
  void Cancel();
  /// The server's request id (known once the stream has ended), for its log.
  const std::string& request_id() const { return request_id_; }

 private:
  friend class GraspClient;
  PlanStream();

  std::unique_ptr<grpc::ClientContext> context_;
  std::unique_ptr<grpc::ClientReader<v1::PlanGraspsResponse>> reader_;
  std::vector<std::string> tool_set_;  // The request's, to give each grasp its tool index.
  std::vector<GraspCandidate> found_;
  absl::Status decode_error_;  // The first grasp that named a gripper outside tool_set_.
  std::unique_ptr<v1::PlanGraspsResponse> summary_;
  bool ended_ = false;
  bool finished_ = false;
  std::string request_id_;
};

/// Calls to one fitgrasp server over one channel. Thread-safe: calls may run concurrently.
class GraspClient {
 public:
  /// Creates the channel (connecting lazily). kInvalidArgument for bad options.
  static absl::StatusOr<std::unique_ptr<GraspClient>> Create(const ClientOptions& options = {});
  ~GraspClient();
  GraspClient(const GraspClient&) = delete;
  GraspClient& operator=(const GraspClient&) = delete;

  /// Plans and returns every grasp at once (unary Plan), ranked best first.
  absl::StatusOr<PlanReply> Plan(const ServicePlanRequest& request,
                                 const CallOptions& call = {}) const;

  /// Plans and calls `on_grasp` for each grasp as the server streams it (found order, on this
  /// thread), then returns the reply with the grasps ranked best first.
  absl::StatusOr<PlanReply> PlanGrasps(const ServicePlanRequest& request,
                                       const std::function<void(const GraspCandidate&)>& on_grasp,
                                       const CallOptions& call = {}) const;

  /// Starts a PlanGrasps call read with PlanStream::Next. The request is sent before this
  /// returns.
  std::unique_ptr<PlanStream> StartPlanGrasps(const ServicePlanRequest& request,
                                              const CallOptions& call = {}) const;

  absl::StatusOr<std::vector<GripperInfo>> ListGrippers(const CallOptions& call = {}) const;

  /// Adds a gripper: its YAML text and every mesh it names (path as written in the YAML -> file
  /// bytes). kInvalidArgument names what is wrong with them; kAlreadyExists unless `replace`.
  absl::StatusOr<GripperInfo> RegisterGripper(const std::string& yaml,
                                              const std::map<std::string, std::string>& meshes,
                                              bool replace = false,
                                              const CallOptions& call = {}) const;

  absl::StatusOr<ServerInfo> GetServerInfo(const CallOptions& call = {}) const;

  /// The retry policy as gRPC service config JSON (what Create puts on the channel).
  static std::string ServiceConfigJson(const ClientOptions& options);

 private:
  explicit GraspClient(const ClientOptions& options);
  std::unique_ptr<grpc::ClientContext> NewContext(const CallOptions& call) const;

  ClientOptions options_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::GraspPlanner::Stub> stub_;
};

}  // namespace fitgrasp::client
