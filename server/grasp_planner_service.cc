#include "server/grasp_planner_service.h"

#include <spdlog/spdlog.h>

#include <map>
#include <string>

#include "proto/convert/convert.h"
#include "server/grpc_status.h"
#include "server/plan_stream_reactor.h"
#include "server/pooled_unary_reactor.h"

namespace fitgrasp::server {

grpc::ServerWriteReactor<v1::PlanGraspsResponse>* GraspPlannerService::PlanGrasps(
    grpc::CallbackServerContext* context, const v1::PlanRequest* request) {
  return PlanStreamReactor::Start(service_, context, request);
}

grpc::ServerUnaryReactor* GraspPlannerService::Plan(grpc::CallbackServerContext* context,
                                                    const v1::PlanRequest* request,
                                                    v1::PlanResponse* response) {
  const CallInfo call = service_->request_ids->Start(context);
  auto plan = service_->runner->Prepare(*request, call.request_id, call.arrival, call.deadline);
  if (!plan.ok()) {
    spdlog::info("[{}] Plan refused: {}", call.request_id, plan.status().ToString());
    service_->metrics->RpcFinished("Plan", static_cast<grpc::StatusCode>(plan.status().code()));
    grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
    reactor->Finish(ToGrpcStatus(plan.status()));
    return reactor;
  }
  return PooledUnaryReactor::Start(
      service_, "Plan", call,
      [this, prepared = *std::move(plan), request, response](const std::atomic<bool>& cancel) {
        auto reply = service_->runner->Run(prepared, *request, cancel,
                                           [](const GraspCandidate&, int, const std::string&) {});
        if (!reply.ok()) return ToGrpcStatus(reply.status());
        for (size_t i = 0; i < reply->result.grasps.size(); ++i) {
          const GraspCandidate& g = reply->result.grasps[i];
          convert::ToProto(g, reply->ranking[i], reply->tools[static_cast<size_t>(g.tool)],
                           response->add_grasps());
        }
        convert::ToProto(*reply, response->mutable_summary());
        return grpc::Status::OK;
      });
}

grpc::ServerUnaryReactor* GraspPlannerService::ListGrippers(grpc::CallbackServerContext* context,
                                                            const v1::ListGrippersRequest*,
                                                            v1::ListGrippersResponse* response) {
  for (const GripperInfo& g : service_->models->List())
    convert::ToProto(g, response->add_grippers());
  service_->metrics->RpcFinished("ListGrippers", grpc::StatusCode::OK);
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(grpc::Status::OK);
  return reactor;
}

grpc::ServerUnaryReactor* GraspPlannerService::RegisterGripper(
    grpc::CallbackServerContext* context, const v1::RegisterGripperRequest* request,
    v1::RegisterGripperResponse* response) {
  const CallInfo call = service_->request_ids->Start(context);
  return PooledUnaryReactor::Start(
      service_, "RegisterGripper", call, [this, call, request, response](const std::atomic<bool>&) {
        const std::map<std::string, std::string> meshes(request->meshes().begin(),
                                                        request->meshes().end());
        auto info = service_->models->Register(request->yaml(), meshes, request->replace());
        if (!info.ok()) {
          spdlog::info("[{}] RegisterGripper refused: {}", call.request_id,
                       info.status().ToString());
          return ToGrpcStatus(info.status());
        }
        spdlog::info("[{}] registered gripper '{}' (sha256 {})", call.request_id, info->name,
                     info->sha256);
        service_->health->SetPlannerReady(service_->models->num_grippers() > 0);
        convert::ToProto(*info, response->mutable_gripper());
        return grpc::Status::OK;
      });
}

grpc::ServerUnaryReactor* GraspPlannerService::GetServerInfo(grpc::CallbackServerContext* context,
                                                             const v1::GetServerInfoRequest*,
                                                             v1::ServerInfo* response) {
  ServerInfo info = service_->info;
  info.grippers = service_->models->List();
  info.models = {service_->models->detector()};
  info.explorers = service_->models->explorers();
  info.default_gripper = service_->models->default_gripper();
  convert::ToProto(info, response);
  service_->metrics->RpcFinished("GetServerInfo", grpc::StatusCode::OK);
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(grpc::Status::OK);
  return reactor;
}

}  // namespace fitgrasp::server
