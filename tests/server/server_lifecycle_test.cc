// fitgrasp-server's life: health (readiness follows the grippers, everything NOT_SERVING on
// drain), reflection, server info, gripper registration, and the SIGTERM drain of streams in
// flight. The real binary on 127.0.0.1 with ephemeral ports.
#include <signal.h>

#include <chrono>
#include <set>
#include <string>

#include "grpc/health/v1/health.grpc.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"
#include <gmock/gmock.h>
#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "client/grasp_client.h"
#include "tests/server/server_process.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using testing::IsOk;
using testing::StatusIs;

namespace reflection = grpc::reflection::v1alpha;
using HealthStatus = grpc::health::v1::HealthCheckResponse;

constexpr const char* kPlanner = "fitgrasp.v1.GraspPlanner";

// grpc.health.v1 Check: the status, or UNKNOWN when the call fails.
HealthStatus::ServingStatus Health(const std::string& address, const std::string& service,
                                   grpc::StatusCode* code = nullptr) {
  const auto stub = grpc::health::v1::Health::NewStub(
      grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  HealthStatus response;
  const grpc::Status status = stub->Check(&context, request, &response);
  if (code != nullptr) *code = status.error_code();
  return status.ok() ? response.status() : HealthStatus::UNKNOWN;
}

// A grpc.health.v1 Watch of `service`, read update by update.
class HealthWatch {
 public:
  HealthWatch(const std::string& address, const std::string& service)
      : stub_(grpc::health::v1::Health::NewStub(
            grpc::CreateChannel(address, grpc::InsecureChannelCredentials()))) {
    context_.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    grpc::health::v1::HealthCheckRequest request;
    request.set_service(service);
    reader_ = stub_->Watch(&context_, request);
  }
  ~HealthWatch() {
    context_.TryCancel();
    HealthStatus ignored;
    while (reader_->Read(&ignored)) {
    }
    (void)reader_->Finish();
  }
  // The next status the server sends; UNKNOWN when the stream ends.
  HealthStatus::ServingStatus Next() {
    HealthStatus response;
    return reader_->Read(&response) ? response.status() : HealthStatus::UNKNOWN;
  }

 private:
  std::unique_ptr<grpc::health::v1::Health::Stub> stub_;
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReader<HealthStatus>> reader_;
};

ServicePlanRequest QuickRequest(const std::string& gripper = "") {
  ServicePlanRequest request;
  request.gripper = gripper;
  request.cloud = testing::ShaftOnTable();
  request.seed = 7;
  request.max_grasps = 2;
  request.overrides.max_isf_runs = 60;
  request.overrides.time_budget_s = 30.0;
  return request;
}

TEST(ServerLifecycleTest, PlannerIsNotServingUntilAGripperIsRegistered) {
  auto server = testing::ServerProcess::Start({.no_grippers = true});
  ASSERT_THAT(server, IsOk());
  const std::string address = (*server)->address();
  const auto client = client::GraspClient::Create({.target = address});
  ASSERT_THAT(client, IsOk());
  grpc::StatusCode unknown_code = grpc::StatusCode::OK;

  EXPECT_EQ(Health(address, ""), HealthStatus::SERVING);
  EXPECT_EQ(Health(address, kPlanner), HealthStatus::NOT_SERVING);
  EXPECT_EQ(Health(address, "no.such.Service", &unknown_code), HealthStatus::UNKNOWN);
  EXPECT_EQ(unknown_code, grpc::StatusCode::NOT_FOUND);
  const auto probe_down = testing::RunCommand(testing::HealthProbeBinary(),
                                              {"--address", address, "--service", kPlanner});
  EXPECT_EQ(probe_down.exit_code, 1);
  EXPECT_THAT(probe_down.output, HasSubstr("NOT_SERVING"));
  EXPECT_THAT((*client)->Plan(QuickRequest()), StatusIs(absl::StatusCode::kFailedPrecondition));

  const testing::GripperFiles files = testing::DefaultGripperFiles();
  const auto registered = (*client)->RegisterGripper(files.yaml, files.meshes);

  ASSERT_THAT(registered, IsOk());
  EXPECT_EQ(registered->name, "default");
  EXPECT_TRUE(registered->is_default);
  EXPECT_EQ(Health(address, kPlanner), HealthStatus::SERVING);
  EXPECT_EQ(testing::RunCommand(testing::HealthProbeBinary(),
                                {"--address", address, "--service", kPlanner})
                .exit_code,
            0);
  EXPECT_THAT((*client)->Plan(QuickRequest()), IsOk());
  EXPECT_THAT((*client)->RegisterGripper(files.yaml, files.meshes),
              StatusIs(absl::StatusCode::kAlreadyExists));
  EXPECT_THAT((*client)->RegisterGripper(files.yaml, files.meshes, /*replace=*/true), IsOk());
  EXPECT_EQ((*server)->Stop(), 0) << (*server)->Log();
}

TEST(ServerLifecycleTest, ProbeFailsWhenNothingListens) {
  auto server = testing::ServerProcess::Start();
  ASSERT_THAT(server, IsOk());
  const std::string address = (*server)->address();
  ASSERT_EQ((*server)->Stop(), 0);

  const auto probe = testing::RunCommand(testing::HealthProbeBinary(),
                                         {"--address", address, "--timeout-ms", "500"});

  EXPECT_EQ(probe.exit_code, 1);
  EXPECT_THAT(probe.output, HasSubstr("fitgrasp-health:"));
}

TEST(ServerLifecycleTest, ServerInfoReportsVersionsLimitsGrippersAndTheEmptyDetectorSlot) {
  auto server = testing::ServerProcess::Start({.queue_depth = 3, .max_cloud_points = 250'000});
  ASSERT_THAT(server, IsOk());
  const auto client = client::GraspClient::Create({.target = (*server)->address()});

  const auto info = (*client)->GetServerInfo();
  const auto grippers = (*client)->ListGrippers();

  ASSERT_THAT(info, IsOk());
  EXPECT_EQ(info->api_version, "fitgrasp.v1");
  EXPECT_FALSE(info->server_version.empty());
  EXPECT_THAT(info->grpc_version, HasSubstr("1."));
  EXPECT_EQ(info->limits.queue_depth, 3);
  EXPECT_EQ(info->limits.max_cloud_points, 250'000);
  EXPECT_GE(info->limits.max_receive_message_bytes, 12 * 250'000);
  EXPECT_EQ(info->limits.max_tool_set, 10);  // limits.max_tool_set, unset in the test config.
  ASSERT_EQ(info->grippers.size(), 10u);     // The ten shipped grippers/ folders.
  EXPECT_EQ(info->grippers[0].sha256.size(), 64u);
  EXPECT_EQ(info->default_gripper, "default");
  ASSERT_EQ(info->models.size(), 1u);
  EXPECT_EQ(info->models[0].kind, "detector");
  EXPECT_FALSE(info->models[0].loaded);
  EXPECT_THAT(info->explorers, Contains("baseline"));
  EXPECT_EQ(info->planner_options.size(), ListPlannerOverrides().size());
  ASSERT_THAT(grippers, IsOk());
  ASSERT_EQ(grippers->size(), 10u);
  EXPECT_EQ((*grippers)[0].sha256, info->grippers[0].sha256);
}

// The reflection answers needed by grpcurl-like tools: the service list, then the service's
// file with its imports, from which the full descriptor can be rebuilt (grpc issue #32821).
TEST(ServerLifecycleTest, ReflectionListsAndDescribesTheService) {
  auto server = testing::ServerProcess::Start();
  ASSERT_THAT(server, IsOk());
  const auto stub = reflection::ServerReflection::NewStub(
      grpc::CreateChannel((*server)->address(), grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  const auto stream = stub->ServerReflectionInfo(&context);
  reflection::ServerReflectionRequest list;
  list.set_list_services("*");
  reflection::ServerReflectionRequest describe;
  describe.set_file_containing_symbol(kPlanner);
  reflection::ServerReflectionResponse services;
  reflection::ServerReflectionResponse files;

  ASSERT_TRUE(stream->Write(list));
  ASSERT_TRUE(stream->Read(&services));
  ASSERT_TRUE(stream->Write(describe));
  ASSERT_TRUE(stream->Read(&files));
  stream->WritesDone();
  const grpc::Status status = stream->Finish();

  ASSERT_TRUE(status.ok()) << status.error_message();
  std::set<std::string> names;
  for (const auto& s : services.list_services_response().service()) names.insert(s.name());
  EXPECT_THAT(names, Contains(kPlanner));
  EXPECT_THAT(names, Contains("grpc.health.v1.Health"));
  ASSERT_TRUE(files.has_file_descriptor_response()) << files.error_response().error_message();
  google::protobuf::DescriptorPool pool;
  const auto& protos = files.file_descriptor_response().file_descriptor_proto();
  for (int pass = 0; pass < protos.size(); ++pass) {  // Dependencies may come in any order.
    for (const std::string& bytes : protos) {
      google::protobuf::FileDescriptorProto file;
      ASSERT_TRUE(file.ParseFromString(bytes));
      if (pool.FindFileByName(file.name()) != nullptr) continue;
      bool ready = true;
      for (const std::string& dep : file.dependency()) ready &= pool.FindFileByName(dep) != nullptr;
      if (ready) {
        ASSERT_NE(pool.BuildFile(file), nullptr) << file.name();
      }
    }
  }
  const google::protobuf::ServiceDescriptor* service = pool.FindServiceByName(kPlanner);
  ASSERT_NE(service, nullptr);
  EXPECT_EQ(service->method_count(), 5);
  ASSERT_NE(service->FindMethodByName("PlanGrasps"), nullptr);
  EXPECT_TRUE(service->FindMethodByName("PlanGrasps")->server_streaming());
  EXPECT_NE(pool.FindMessageTypeByName("fitgrasp.v1.GraspCandidate"), nullptr);
}

TEST(ServerLifecycleTest, SigtermDrainsTheStreamsInFlight) {
  auto server = testing::ServerProcess::Start({.health_grace_s = 1.0, .drain_timeout_s = 30.0});
  ASSERT_THAT(server, IsOk());
  const std::string address = (*server)->address();
  const auto client = client::GraspClient::Create({.target = address});
  ServicePlanRequest request = QuickRequest();
  request.max_grasps = 1000;
  request.overrides.max_isf_runs = 100'000;
  request.overrides.time_budget_s = 2.5;
  // Closed once it has seen the drain: an open Watch would hold the drain until its timeout.
  auto watch = std::make_unique<HealthWatch>(address, kPlanner);
  ASSERT_EQ(watch->Next(), HealthStatus::SERVING);
  const auto stream = (*client)->StartPlanGrasps(request);
  ASSERT_TRUE(stream->Next().has_value());

  (*server)->Signal(SIGTERM);
  const HealthStatus::ServingStatus during_drain = watch->Next();
  watch.reset();
  const auto reply = stream->Finish();
  const int exit_code = (*server)->Stop();

  EXPECT_EQ(during_drain, HealthStatus::NOT_SERVING);
  ASSERT_THAT(reply, IsOk()) << (*server)->Log();
  EXPECT_EQ(reply->result.stop_reason, "time_budget");
  EXPECT_GE(reply->result.grasps.size(), 1u);
  EXPECT_EQ(exit_code, 0) << (*server)->Log();
  EXPECT_THAT((*server)->Log(), HasSubstr("draining"));
  EXPECT_THAT((*server)->Log(), HasSubstr("drained"));
}

TEST(ServerLifecycleTest, SecondServerOnTheSamePortFailsToStart) {
  auto first = testing::ServerProcess::Start();
  ASSERT_THAT(first, IsOk());
  const std::string port = std::to_string((*first)->port());

  const auto second = testing::RunCommand(
      testing::ServerBinary(), {"--config", testing::SourcePath("deploy/fitgrasp-server.yaml"),
                                "--listen", "127.0.0.1:" + port, "--metrics-listen", "off"});

  EXPECT_EQ(second.exit_code, 1);
  EXPECT_THAT(second.output, HasSubstr("cannot listen on '127.0.0.1:" + port + "'"));
}

TEST(ServerLifecycleTest, BadConfigExitsWithCodeTwo) {
  const auto run =
      testing::RunCommand(testing::ServerBinary(), {"--config", "/nonexistent/server.yaml"});

  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("config file not found"));
}

}  // namespace
}  // namespace fitgrasp
