#include "client/grasp_client.h"

#include <chrono>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>

#include "client/grpc_status.h"
#include "proto/convert/convert.h"

namespace fitgrasp::client {
namespace {

std::string TrailingRequestId(const grpc::ClientContext& context) {
  const auto& trailers = context.GetServerTrailingMetadata();
  const auto it = trailers.find("x-request-id");
  return it == trailers.end() ? "" : std::string(it->second.data(), it->second.size());
}

}  // namespace

absl::Status Validate(const ClientOptions& o) {
  if (o.target.empty()) return absl::InvalidArgumentError("target must not be empty");
  if (!(o.timeout_s > 0.0) || !std::isfinite(o.timeout_s)) {
    return absl::InvalidArgumentError(absl::StrCat("timeout_s must be > 0, got ", o.timeout_s));
  }
  if (o.keepalive_time_ms < 10'000) {
    return absl::InvalidArgumentError(absl::StrCat(
        "keepalive_time_ms must be >= 10000 (the server's minimum ping interval), got ",
        o.keepalive_time_ms));
  }
  if (o.keepalive_timeout_ms < 100) {
    return absl::InvalidArgumentError(
        absl::StrCat("keepalive_timeout_ms must be >= 100, got ", o.keepalive_timeout_ms));
  }
  if (o.max_send_message_bytes < 1024 || o.max_receive_message_bytes < 1024) {
    return absl::InvalidArgumentError(
        "max_send_message_bytes and max_receive_message_bytes "
        "must be >= 1024");
  }
  if (o.max_attempts < 1 || o.max_attempts > 5) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_attempts must be in [1, 5], got ", o.max_attempts));
  }
  if (!(o.initial_backoff_s > 0.0) || !(o.max_backoff_s >= o.initial_backoff_s)) {
    return absl::InvalidArgumentError(
        "initial_backoff_s must be > 0 and max_backoff_s >= initial_backoff_s");
  }
  return absl::OkStatus();
}

PlanStream::PlanStream() : context_(nullptr) {}

PlanStream::~PlanStream() {
  if (reader_ != nullptr && !finished_) {
    context_->TryCancel();
    v1::PlanGraspsResponse ignored;
    while (reader_->Read(&ignored)) {
    }
    (void)reader_->Finish();
  }
}

std::optional<GraspCandidate> PlanStream::Next() {
  if (ended_) return std::nullopt;
  v1::PlanGraspsResponse message;
  while (reader_->Read(&message)) {
    if (message.has_candidate()) {
      absl::StatusOr<GraspCandidate> grasp = convert::FromProto(message.candidate(), tool_set_);
      if (!grasp.ok()) {
        if (decode_error_.ok()) decode_error_ = grasp.status();
        continue;
      }
      found_.push_back(*std::move(grasp));
      return found_.back();
    }
    if (message.has_summary()) summary_ = std::make_unique<v1::PlanGraspsResponse>(message);
  }
  ended_ = true;
  return std::nullopt;
}

absl::StatusOr<PlanReply> PlanStream::Finish() {
  if (finished_) return absl::FailedPreconditionError("PlanStream::Finish was already called");
  while (Next()) {
  }
  finished_ = true;
  const grpc::Status status = reader_->Finish();
  request_id_ = TrailingRequestId(*context_);
  if (!status.ok()) return FromGrpcStatus(status);
  if (!decode_error_.ok()) return decode_error_;
  if (summary_ == nullptr) {
    return absl::InternalError("the plan stream ended without its summary message");
  }
  return convert::FromProto(summary_->summary(), found_);
}

void PlanStream::Cancel() { context_->TryCancel(); }

std::string GraspClient::ServiceConfigJson(const ClientOptions& o) {
  return absl::StrFormat(
      R"({"loadBalancingConfig":[{"%s":{}}],)"
      R"("methodConfig":[{"name":[{"service":"fitgrasp.v1.GraspPlanner"}],)"
      R"("retryPolicy":{"maxAttempts":%d,"initialBackoff":"%.3fs","maxBackoff":"%.3fs",)"
      R"("backoffMultiplier":2,"retryableStatusCodes":["UNAVAILABLE"]}}]})",
      o.round_robin ? "round_robin" : "pick_first", std::max(2, o.max_attempts),
      o.initial_backoff_s, o.max_backoff_s);
}

GraspClient::GraspClient(const ClientOptions& options) : options_(options) {
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, options.keepalive_time_ms);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, options.keepalive_timeout_ms);
  args.SetInt(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  args.SetMaxSendMessageSize(options.max_send_message_bytes);
  args.SetMaxReceiveMessageSize(options.max_receive_message_bytes);
  if (options.max_attempts > 1) {
    args.SetInt(GRPC_ARG_ENABLE_RETRIES, 1);
    // A request larger than the retry buffer is never retried: let whole clouds be retried.
    args.SetInt(GRPC_ARG_PER_RPC_RETRY_BUFFER_SIZE, options.max_send_message_bytes);
  } else {
    args.SetInt(GRPC_ARG_ENABLE_RETRIES, 0);
  }
  args.SetServiceConfigJSON(ServiceConfigJson(options));
  channel_ = grpc::CreateCustomChannel(options.target, grpc::InsecureChannelCredentials(), args);
  stub_ = v1::GraspPlanner::NewStub(channel_);
}

GraspClient::~GraspClient() = default;

absl::StatusOr<std::unique_ptr<GraspClient>> GraspClient::Create(const ClientOptions& options) {
  if (absl::Status valid = Validate(options); !valid.ok()) return valid;
  return std::unique_ptr<GraspClient>(new GraspClient(options));
}

std::unique_ptr<grpc::ClientContext> GraspClient::NewContext(const CallOptions& call) const {
  auto context = std::make_unique<grpc::ClientContext>();
  const double timeout_s = call.timeout_s.value_or(options_.timeout_s);
  context->set_deadline(std::chrono::system_clock::now() +
                        std::chrono::duration_cast<std::chrono::system_clock::duration>(
                            std::chrono::duration<double>(timeout_s)));
  context->set_wait_for_ready(options_.wait_for_ready);
  if (!call.request_id.empty()) context->AddMetadata("x-request-id", call.request_id);
  return context;
}

absl::StatusOr<PlanReply> GraspClient::Plan(const ServicePlanRequest& request,
                                            const CallOptions& call) const {
  v1::PlanRequest message;
  convert::ToProto(request, &message);
  v1::PlanResponse response;
  const auto context = NewContext(call);
  const grpc::Status status = stub_->Plan(context.get(), message, &response);
  if (!status.ok()) return FromGrpcStatus(status);
  return convert::FromProto(response);
}

std::unique_ptr<PlanStream> GraspClient::StartPlanGrasps(const ServicePlanRequest& request,
                                                         const CallOptions& call) const {
  v1::PlanRequest message;
  convert::ToProto(request, &message);
  std::unique_ptr<PlanStream> stream(new PlanStream());
  stream->tool_set_ = request.tool_set;
  stream->context_ = NewContext(call);
  stream->reader_ = stub_->PlanGrasps(stream->context_.get(), message);
  return stream;
}

absl::StatusOr<PlanReply> GraspClient::PlanGrasps(
    const ServicePlanRequest& request, const std::function<void(const GraspCandidate&)>& on_grasp,
    const CallOptions& call) const {
  const std::unique_ptr<PlanStream> stream = StartPlanGrasps(request, call);
  while (const std::optional<GraspCandidate> grasp = stream->Next()) {
    if (on_grasp) on_grasp(*grasp);
  }
  return stream->Finish();
}

absl::StatusOr<std::vector<GripperInfo>> GraspClient::ListGrippers(const CallOptions& call) const {
  v1::ListGrippersResponse response;
  const auto context = NewContext(call);
  const grpc::Status status = stub_->ListGrippers(context.get(), {}, &response);
  if (!status.ok()) return FromGrpcStatus(status);
  std::vector<GripperInfo> grippers;
  for (const v1::GripperInfo& g : response.grippers()) grippers.push_back(convert::FromProto(g));
  return grippers;
}

absl::StatusOr<GripperInfo> GraspClient::RegisterGripper(
    const std::string& yaml, const std::map<std::string, std::string>& meshes, bool replace,
    const CallOptions& call) const {
  v1::RegisterGripperRequest request;
  request.set_yaml(yaml);
  for (const auto& [path, bytes] : meshes) (*request.mutable_meshes())[path] = bytes;
  request.set_replace(replace);
  v1::RegisterGripperResponse response;
  const auto context = NewContext(call);
  const grpc::Status status = stub_->RegisterGripper(context.get(), request, &response);
  if (!status.ok()) return FromGrpcStatus(status);
  return convert::FromProto(response.gripper());
}

absl::StatusOr<ServerInfo> GraspClient::GetServerInfo(const CallOptions& call) const {
  v1::ServerInfo response;
  const auto context = NewContext(call);
  const grpc::Status status = stub_->GetServerInfo(context.get(), {}, &response);
  if (!status.ok()) return FromGrpcStatus(status);
  return convert::FromProto(response);
}

}  // namespace fitgrasp::client
