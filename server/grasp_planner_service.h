#pragma once

#include "fitgrasp/v1/grasp_planner_service.grpc.pb.h"
#include "server/service_context.h"

namespace fitgrasp::server {

/// fitgrasp.v1.GraspPlanner on gRPC's callback API. Handlers parse, call the runner or the
/// registry, serialize; plans and registrations run on the plan pool (PlanStreamReactor,
/// PooledUnaryReactor), the cheap lookups answer inline.
class GraspPlannerService final : public v1::GraspPlanner::CallbackService {
 public:
  /// `service` is not owned and must outlive the server.
  explicit GraspPlannerService(ServiceContext* service) : service_(service) {}

  grpc::ServerWriteReactor<v1::PlanGraspsResponse>* PlanGrasps(
      grpc::CallbackServerContext* context, const v1::PlanRequest* request) override;
  grpc::ServerUnaryReactor* Plan(grpc::CallbackServerContext* context,
                                 const v1::PlanRequest* request,
                                 v1::PlanResponse* response) override;
  grpc::ServerUnaryReactor* ListGrippers(grpc::CallbackServerContext* context,
                                         const v1::ListGrippersRequest* request,
                                         v1::ListGrippersResponse* response) override;
  grpc::ServerUnaryReactor* RegisterGripper(grpc::CallbackServerContext* context,
                                            const v1::RegisterGripperRequest* request,
                                            v1::RegisterGripperResponse* response) override;
  grpc::ServerUnaryReactor* GetServerInfo(grpc::CallbackServerContext* context,
                                          const v1::GetServerInfoRequest* request,
                                          v1::ServerInfo* response) override;

 private:
  ServiceContext* service_;
};

}  // namespace fitgrasp::server
