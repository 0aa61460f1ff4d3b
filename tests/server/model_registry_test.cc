#include "server/model_registry.h"

#include "absl/strings/str_replace.h"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/server/server_process.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp::server {
namespace {

using ::testing::HasSubstr;
using testing::IsOk;
using testing::StatusIs;

TEST(ModelRegistryTest, LoadsTheShippedGripperFolder) {
  ModelRegistry registry;

  ASSERT_THAT(registry.LoadFolder(testing::SourcePath("grippers")), IsOk());

  const std::vector<GripperInfo> grippers = registry.List();
  // bar, bore, default, flat_pad, narrow_pad, pin, plate, small_bore, thin_pad, washer.
  ASSERT_EQ(grippers.size(), 10u);
  EXPECT_EQ(grippers[0].name, "bar");  // plate's low pads, 10 mm wide.
  EXPECT_FALSE(grippers[0].is_default);
  EXPECT_EQ(grippers[1].name, "bore");
  EXPECT_FALSE(grippers[1].is_default);
  EXPECT_EQ(grippers[2].name, "default");
  EXPECT_TRUE(grippers[2].is_default);
  EXPECT_EQ(grippers[3].name, "flat_pad");
  EXPECT_FALSE(grippers[3].is_default);
  EXPECT_EQ(grippers[4].name, "narrow_pad");  // thin_pad's stroke, 4 mm pads.
  EXPECT_DOUBLE_EQ(grippers[4].min_width, 0.002);
  EXPECT_EQ(grippers[5].name, "pin");
  EXPECT_DOUBLE_EQ(grippers[5].min_width, 0.008);
  EXPECT_EQ(grippers[6].name, "plate");
  EXPECT_EQ(grippers[7].name, "small_bore");  // bore's blades at 2/3 the size.
  EXPECT_DOUBLE_EQ(grippers[7].max_width, 0.010);
  EXPECT_EQ(grippers[8].name, "thin_pad");  // Narrower pads than flat_pad, on another stroke.
  EXPECT_DOUBLE_EQ(grippers[8].min_width, 0.002);
  EXPECT_EQ(grippers[9].name, "washer");  // Blades 2 mm tall, for washers lying flat.
  EXPECT_DOUBLE_EQ(grippers[9].max_width, 0.020);
  EXPECT_THAT(grippers[2].source, HasSubstr("file:"));
  EXPECT_EQ(grippers[2].sha256.size(), 64u);
  EXPECT_DOUBLE_EQ(grippers[2].max_width, 0.030);
  EXPECT_THAT(registry.Find(""), IsOk());
}

TEST(ModelRegistryTest, UploadedGripperHasTheChecksumOfTheSameFiles) {
  ModelRegistry from_files;
  ASSERT_THAT(from_files.LoadFolder(testing::SourcePath("grippers")), IsOk());
  const testing::GripperFiles files = testing::DefaultGripperFiles();
  const std::string renamed = absl::StrReplaceAll(files.yaml, {{"name: default", "name: copy"}});
  ModelRegistry uploaded;

  const auto same = uploaded.Register(files.yaml, files.meshes, false);
  const auto other = uploaded.Register(renamed, files.meshes, false);

  ASSERT_THAT(same, IsOk());
  ASSERT_THAT(other, IsOk());
  EXPECT_EQ(same->sha256, from_files.List()[2].sha256);  // "default", after "bar" and "bore".
  EXPECT_NE(other->sha256, same->sha256);
  EXPECT_EQ(same->source, "rpc");
  EXPECT_EQ(uploaded.num_grippers(), 2);
}

TEST(ModelRegistryTest, RegistrationErrorsNameTheProblem) {
  const testing::GripperFiles files = testing::DefaultGripperFiles();
  std::map<std::string, std::string> missing = files.meshes;
  missing.erase("finger_positive_body.stl");
  std::map<std::string, std::string> extra = files.meshes;
  extra["spare.stl"] = "solid x\nendsolid x\n";
  std::map<std::string, std::string> garbage = files.meshes;
  garbage["finger_negative_body.stl"] = "not a mesh";
  ModelRegistry registry;

  EXPECT_THAT(
      registry.Register("name: [unclosed", files.meshes, false),
      StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("RegisterGripperRequest.yaml:1")));
  EXPECT_THAT(registry.Register(files.yaml, missing, false),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("finger_positive_body.stl")));
  EXPECT_THAT(registry.Register(files.yaml, extra, false),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("meshes[spare.stl]")));
  // Planner defaults are checked at registration, not at the first plan. `line` goes into the
  // YAML's planner section (the default gripper has one).
  auto with_planner = [&](const std::string& line) {
    std::string yaml = files.yaml;
    const size_t at = yaml.find("\nplanner:");
    if (at == std::string::npos) return yaml + "planner:\n  " + line + "\n";
    return yaml.insert(yaml.find('\n', at + 1) + 1, "  " + line + "\n");
  };
  EXPECT_THAT(registry.Register(with_planner("max_grapes: 3"), files.meshes, false),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       HasSubstr("field 'planner.max_grapes': unknown planner option")));
  EXPECT_THAT(registry.Register(with_planner("max_grasps: 0"), files.meshes, false),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("planner.max_grasps")));
  EXPECT_THAT(
      registry.Register(files.yaml, garbage, false),
      StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("meshes[finger_negative_body.stl]")));
  EXPECT_EQ(registry.num_grippers(), 0);
}

TEST(ModelRegistryTest, NamesAreNotReplacedUnlessAsked) {
  ModelRegistry registry;
  ASSERT_THAT(registry.LoadFolder(testing::SourcePath("grippers")), IsOk());
  const testing::GripperFiles files = testing::DefaultGripperFiles();
  const std::string copy = absl::StrReplaceAll(files.yaml, {{"name: default", "name: copy"}});
  ASSERT_THAT(registry.Register(copy, files.meshes, false), IsOk());

  EXPECT_THAT(registry.Register(files.yaml, files.meshes, true),
              StatusIs(absl::StatusCode::kAlreadyExists, HasSubstr("loaded from file:")));
  EXPECT_THAT(registry.Register(copy, files.meshes, false),
              StatusIs(absl::StatusCode::kAlreadyExists, HasSubstr("set replace")));
  EXPECT_THAT(registry.Register(copy, files.meshes, true), IsOk());
}

TEST(ModelRegistryTest, RegistrationStopsAtTheLimit) {
  ModelRegistry registry({.default_gripper = "", .max_registered_grippers = 1});
  const testing::GripperFiles files = testing::DefaultGripperFiles();
  const std::string copy = absl::StrReplaceAll(files.yaml, {{"name: default", "name: copy"}});
  ASSERT_THAT(registry.Register(files.yaml, files.meshes, false), IsOk());

  EXPECT_THAT(registry.Register(copy, files.meshes, false),
              StatusIs(absl::StatusCode::kResourceExhausted, HasSubstr("max_registered")));
}

TEST(ModelRegistryTest, FindNamesTheKnownGrippers) {
  ModelRegistry registry({.default_gripper = ""});
  ASSERT_THAT(registry.LoadFolder(testing::SourcePath("grippers")), IsOk());
  ModelRegistry empty({.default_gripper = ""});

  ModelRegistry one({.default_gripper = ""});
  const testing::GripperFiles files = testing::DefaultGripperFiles();
  ASSERT_THAT(one.Register(files.yaml, files.meshes, false), IsOk());

  EXPECT_THAT(registry.Find("vacuum"),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("unknown gripper 'vacuum' (loaded: "
                                                              "bar, bore, default, flat_pad, "
                                                              "narrow_pad, pin, plate, small_bore, "
                                                              "thin_pad, washer)")));
  // No configured default: the only gripper is the default, of ten none is.
  EXPECT_THAT(one.Find(""), IsOk());
  EXPECT_THAT(registry.Find(""), StatusIs(absl::StatusCode::kFailedPrecondition,
                                          HasSubstr("no default gripper (10 loaded)")));
  EXPECT_THAT(empty.Find(""), StatusIs(absl::StatusCode::kFailedPrecondition));
}

TEST(ModelRegistryTest, DetectorSlotIsEmpty) {
  const ModelRegistry registry;

  const ModelSlotInfo detector = registry.detector();

  EXPECT_EQ(detector.kind, "detector");
  EXPECT_FALSE(detector.loaded);
  EXPECT_TRUE(detector.sha256.empty());
  EXPECT_THAT(registry.explorers(), ::testing::ElementsAre("auto", "baseline"));
}

TEST(ModelRegistryTest, MissingFolderIsNotFound) {
  ModelRegistry registry;

  EXPECT_THAT(registry.LoadFolder("/nonexistent/grippers"),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("/nonexistent/grippers")));
}

}  // namespace
}  // namespace fitgrasp::server
