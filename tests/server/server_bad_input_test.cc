// Bad input never crashes or wedges fitgrasp-server: each malformed request gets the right code
// and a message naming the problem, and the next good request still works. Requests are built
// as raw messages, so the client library's own checks do not hide anything.
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_replace.h"
#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "fitgrasp/v1/grasp_planner_service.grpc.pb.h"
#include "proto/convert/convert.h"
#include "tests/server/server_process.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;
using testing::IsOk;

constexpr int kMaxPoints = 300'000;  // TestServerConfig's limit.

// A request the server plans quickly and well.
v1::PlanRequest GoodRequest() {
  v1::PlanRequest request;
  convert::ToProto(testing::ShaftOnTable(), request.mutable_cloud());
  request.set_max_grasps(1);
  request.set_seed(7);
  request.mutable_overrides()->set_max_isf_runs(40);
  request.mutable_overrides()->set_time_budget_s(30.0);
  return request;
}

std::string PackedFloats(const std::vector<float>& values) {
  std::string bytes(values.size() * sizeof(float), '\0');
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

// A cloud of `n` points on a 1 mm grid, with point `bad` (if >= 0) set to `value`.
std::string GridCloud(int n, int bad = -1, float value = 0.0f) {
  std::vector<float> xyz;
  for (int i = 0; i < n; ++i) {
    xyz.insert(xyz.end(),
               {0.001f * static_cast<float>(i % 100), 0.001f * static_cast<float>(i / 100), 0.5f});
  }
  if (bad >= 0) xyz[static_cast<size_t>(3 * bad + 1)] = value;
  return PackedFloats(xyz);
}

void SetTools(v1::PlanRequest* r, const std::vector<std::string>& grippers) {
  r->clear_tool_set();
  for (const std::string& g : grippers) r->add_tool_set(g);
}

// A mutation that makes the request a tool set of `grippers`.
std::function<void(v1::PlanRequest*)> ToolSet(std::vector<std::string> grippers) {
  return [grippers = std::move(grippers)](v1::PlanRequest* r) { SetTools(r, grippers); };
}

struct BadPlan {
  std::string name;
  std::function<void(v1::PlanRequest*)> mutate;
  grpc::StatusCode code;
  std::string message;  // A part of the error message.
};

void PrintTo(const BadPlan& bad, std::ostream* os) { *os << bad.name; }

std::vector<BadPlan> BadPlans() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  return {
      {"EmptyCloud", [](v1::PlanRequest* r) { r->mutable_cloud()->clear_points_xyz(); },
       grpc::StatusCode::INVALID_ARGUMENT, "cloud has no points"},
      {"NanPoint",
       [=](v1::PlanRequest* r) {
         r->mutable_cloud()->set_points_xyz(GridCloud(500, 17, nan));
         r->mutable_cloud()->clear_normals_xyz();
       },
       grpc::StatusCode::INVALID_ARGUMENT, "cloud point 17 is not finite"},
      {"InfinitePoint",
       [=](v1::PlanRequest* r) {
         r->mutable_cloud()->set_points_xyz(GridCloud(500, 3, inf));
         r->mutable_cloud()->clear_normals_xyz();
       },
       grpc::StatusCode::INVALID_ARGUMENT, "cloud point 3 is not finite"},
      {"NanNormal",
       [=](v1::PlanRequest* r) {
         std::string* normals = r->mutable_cloud()->mutable_normals_xyz();
         std::memcpy(normals->data() + 12 * 5 + 8, &nan, sizeof(float));
       },
       grpc::StatusCode::INVALID_ARGUMENT, "cloud normal 5 is not finite"},
      {"ByteLengthNotAMultipleOf12",
       [](v1::PlanRequest* r) { r->mutable_cloud()->mutable_points_xyz()->push_back('\0'); },
       grpc::StatusCode::INVALID_ARGUMENT, "not a multiple of 12"},
      {"CloudOverTheLimit",
       [](v1::PlanRequest* r) {
         r->mutable_cloud()->set_points_xyz(GridCloud(kMaxPoints + 1));
         r->mutable_cloud()->clear_normals_xyz();
       },
       grpc::StatusCode::INVALID_ARGUMENT, "this server's limit is 300000"},
      {"NormalsOfAnotherLength",
       [](v1::PlanRequest* r) { r->mutable_cloud()->set_normals_xyz(GridCloud(3)); },
       grpc::StatusCode::INVALID_ARGUMENT, "cloud.normals_xyz"},
      {"OrganizedSizeMismatch",
       [](v1::PlanRequest* r) {
         r->mutable_cloud()->set_width(7);
         r->mutable_cloud()->set_height(3);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "cloud.width x cloud.height = 7 x 3"},
      {"MillimetreCloud",
       [](v1::PlanRequest* r) {
         std::vector<float> xyz;
         for (int i = 0; i < 400; ++i)
           xyz.insert(xyz.end(), {static_cast<float>(i), static_cast<float>(2 * i), 500.0f});
         r->mutable_cloud()->set_points_xyz(PackedFloats(xyz));
         r->mutable_cloud()->clear_normals_xyz();
       },
       grpc::StatusCode::INVALID_ARGUMENT, "millimetres"},
      {"UnknownGripper", [](v1::PlanRequest* r) { r->set_gripper("vacuum_cup"); },
       grpc::StatusCode::NOT_FOUND, "unknown gripper 'vacuum_cup'"},
      {"InvertedRoi",
       [](v1::PlanRequest* r) {
         r->mutable_roi()->mutable_min()->set_x(1.0);
         r->mutable_roi()->mutable_max()->set_x(-1.0);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "roi.min must be <= max"},
      {"NanRoi", [=](v1::PlanRequest* r) { r->mutable_roi()->mutable_max()->set_z(nan); },
       grpc::StatusCode::INVALID_ARGUMENT, "roi is not finite"},
      {"RoiAwayFromTheCloud",
       [](v1::PlanRequest* r) {
         r->mutable_roi()->mutable_min()->set_z(5.0);
         r->mutable_roi()->mutable_max()->set_z(6.0);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "region of interest holds 0 points"},
      {"TimeBudgetAboveTheLimit",
       [](v1::PlanRequest* r) { r->mutable_overrides()->set_time_budget_s(1e9); },
       grpc::StatusCode::INVALID_ARGUMENT, "time_budget_s 1e+09 is outside (0, 60]"},
      {"NamedOptionAboveTheLimit",
       [](v1::PlanRequest* r) {
         (*r->mutable_overrides()->mutable_by_name())["max_isf_runs"] = 1e6;
       },
       grpc::StatusCode::INVALID_ARGUMENT, "max_isf_runs 1000000 is outside [1, 100000]"},
      {"ShortListAboveTheLimit",
       [](v1::PlanRequest* r) {
         (*r->mutable_overrides()->mutable_by_name())["short_list_isf_runs"] = 2e5;
       },
       grpc::StatusCode::INVALID_ARGUMENT, "short_list_isf_runs 200000 is outside [0, 100000]"},
      {"UnknownNamedOption",
       [](v1::PlanRequest* r) { (*r->mutable_overrides()->mutable_by_name())["warp_speed"] = 1; },
       grpc::StatusCode::INVALID_ARGUMENT, "unknown planner option 'warp_speed'"},
      {"ZeroGrasps", [](v1::PlanRequest* r) { r->set_max_grasps(0); },
       grpc::StatusCode::INVALID_ARGUMENT, "max_grasps 0 is outside"},
      {"BadPlannerSetting",
       [](v1::PlanRequest* r) { r->mutable_overrides()->set_min_finger_coverage(2.0); },
       grpc::StatusCode::INVALID_ARGUMENT, "min_finger_coverage"},
      {"BadBinPose",
       [](v1::PlanRequest* r) {
         r->mutable_bin()->mutable_x_cb()->mutable_orientation()->set_w(3);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "bin.x_cb.orientation"},
      {"RcnnWithoutDetector", [](v1::PlanRequest* r) { r->set_explorer(v1::EXPLORER_RCNN); },
       grpc::StatusCode::FAILED_PRECONDITION, "needs a detector model"},
      {"UnknownGripperInAToolSet", ToolSet({"default", "vacuum_cup"}), grpc::StatusCode::NOT_FOUND,
       "tool_set[1] 'vacuum_cup': unknown gripper 'vacuum_cup'"},
      {"GripperTwiceInAToolSet", ToolSet({"pin", "default", "pin"}),
       grpc::StatusCode::INVALID_ARGUMENT, "tool_set names gripper 'pin' twice"},
      {"GripperAndToolSet",
       [](v1::PlanRequest* r) {
         r->set_gripper("default");
         SetTools(r, {"pin", "plate"});
       },
       grpc::StatusCode::INVALID_ARGUMENT,
       "PlanRequest.gripper 'default' and tool_set [pin, plate] are both set"},
      {"ToolSetOverTheLimit",
       ToolSet(
           {"default", "pin", "plate", "bore", "flat_pad", "thin_pad", "a", "b", "c", "d", "e"}),
       grpc::StatusCode::INVALID_ARGUMENT, "tool_set names 11 grippers; this server's limit is 10"},
      {"EmptyNameInAToolSet", ToolSet({"default", ""}), grpc::StatusCode::INVALID_ARGUMENT,
       "tool_set[1] is empty"},
      {"BadPlannerSettingInAToolSet",
       [](v1::PlanRequest* r) {
         SetTools(r, {"default", "pin"});
         r->mutable_overrides()->set_min_finger_coverage(2.0);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "tool_set[0] 'default': planner settings"},
  };
}

// One server per test suite, talked to through raw stubs (one channel per test).
class BadInputFixture : public testing::SharedServerTest {
 protected:
  void SetUp() override {
    SharedServerTest::SetUp();
    if (HasFatalFailure()) return;
    stub_ = v1::GraspPlanner::NewStub(
        grpc::CreateChannel(server().address(), grpc::InsecureChannelCredentials()));
  }

  // The status of a streaming plan, and how many candidates came before it.
  grpc::Status Stream(const v1::PlanRequest& request, int* candidates) const {
    const testing::RawPlanStream raw = testing::StreamPlanRaw(server().address(), request);
    *candidates = raw.candidates();
    return raw.status;
  }
  grpc::Status Unary(const v1::PlanRequest& request) const {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
    v1::PlanResponse response;
    return stub_->Plan(&context, request, &response);
  }

  std::unique_ptr<v1::GraspPlanner::Stub> stub_;
};

class ServerBadInputTest : public BadInputFixture, public ::testing::WithParamInterface<BadPlan> {};

TEST_P(ServerBadInputTest, IsRefusedByNameAndTheNextGoodRequestWorks) {
  const BadPlan& bad = GetParam();
  v1::PlanRequest request = GoodRequest();
  bad.mutate(&request);
  int candidates = -1;

  const grpc::Status streamed = Stream(request, &candidates);
  const grpc::Status unary = Unary(request);
  const grpc::Status good = Stream(GoodRequest(), &candidates);

  EXPECT_EQ(streamed.error_code(), bad.code) << streamed.error_message();
  EXPECT_THAT(streamed.error_message(), HasSubstr(bad.message));
  EXPECT_EQ(unary.error_code(), bad.code) << unary.error_message();
  EXPECT_THAT(unary.error_message(), HasSubstr(bad.message));
  EXPECT_TRUE(good.ok()) << good.error_message() << "\n" << server().Log();
  EXPECT_EQ(candidates, 1);
}

INSTANTIATE_TEST_SUITE_P(EveryBadPlan, ServerBadInputTest, ::testing::ValuesIn(BadPlans()),
                         [](const ::testing::TestParamInfo<BadPlan>& param) {
                           return param.param.name;
                         });

struct BadGripper {
  std::string name;
  std::function<void(v1::RegisterGripperRequest*)> mutate;
  grpc::StatusCode code;
  std::string message;
};

std::vector<BadGripper> BadGrippers() {
  return {
      {"YamlSyntax", [](v1::RegisterGripperRequest* r) { r->set_yaml("name: [unclosed\n"); },
       grpc::StatusCode::INVALID_ARGUMENT, "RegisterGripperRequest.yaml:"},
      {"NotAMapping", [](v1::RegisterGripperRequest* r) { r->set_yaml("- a\n- b\n"); },
       grpc::StatusCode::INVALID_ARGUMENT, "expected a YAML mapping"},
      {"BadWidth",
       [](v1::RegisterGripperRequest* r) {
         r->set_yaml(absl::StrReplaceAll(r->yaml(), {{"min: 0.010", "min: 0.050"}}));
       },
       grpc::StatusCode::INVALID_ARGUMENT, "width"},
      {"MissingMesh",
       [](v1::RegisterGripperRequest* r) {
         r->mutable_meshes()->erase("finger_negative_body.stl");
       },
       grpc::StatusCode::INVALID_ARGUMENT, "finger_negative_body.stl"},
      {"GarbageMesh",
       [](v1::RegisterGripperRequest* r) {
         (*r->mutable_meshes())["finger_positive_contact.stl"] = "garbage";
       },
       grpc::StatusCode::INVALID_ARGUMENT, "meshes[finger_positive_contact.stl]"},
      {"TakenName", [](v1::RegisterGripperRequest*) {}, grpc::StatusCode::ALREADY_EXISTS,
       "gripper 'default' is loaded from file:"},
  };
}

class ServerBadGripperTest : public BadInputFixture {};

TEST_F(ServerBadGripperTest, MalformedGrippersAreRefusedByNameAndPlanningGoesOn) {
  const testing::GripperFiles files = testing::DefaultGripperFiles();
  for (const BadGripper& bad : BadGrippers()) {
    v1::RegisterGripperRequest request;
    request.set_yaml(files.yaml);
    for (const auto& [path, bytes] : files.meshes) (*request.mutable_meshes())[path] = bytes;
    bad.mutate(&request);
    grpc::ClientContext context;
    v1::RegisterGripperResponse response;
    int candidates = -1;

    const grpc::Status status = stub_->RegisterGripper(&context, request, &response);
    const grpc::Status good = Stream(GoodRequest(), &candidates);

    EXPECT_EQ(status.error_code(), bad.code) << bad.name << ": " << status.error_message();
    EXPECT_THAT(status.error_message(), HasSubstr(bad.message)) << bad.name;
    EXPECT_TRUE(good.ok()) << bad.name << ": " << good.error_message();
  }
}

}  // namespace
}  // namespace fitgrasp
