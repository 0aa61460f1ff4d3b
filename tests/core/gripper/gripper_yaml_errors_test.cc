// Every malformed field of a gripper file: the default gripper's YAML with one line changed,
// loaded from a temporary folder beside copies of its meshes (and a few bad meshes).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/mesh_io.h"
#include "core/gripper/gripper_yaml.h"
#include "tests/core/geometry/scoped_temp_dir.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::DefaultGripper;
using ::fitgrasp::testing::ScopedTempDir;
using ::fitgrasp::testing::SourcePath;
using ::fitgrasp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr absl::StatusCode kInvalid = absl::StatusCode::kInvalidArgument;

// Replace `lines` lines, starting with the first one containing `find`, by `replacement` (empty:
// delete them). The error must name `field` and the line holding `anchor` (default: the first
// line of `replacement`).
struct ErrorCase {
  std::string name;
  std::string find;
  std::string replacement;
  std::string field;
  std::string anchor = "";
  absl::StatusCode code = kInvalid;
  std::string detail = "";  // Optional extra text the message must contain.
  int lines = 1;
};

// Names the case in gtest's failure messages.
void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.name; }

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The mutated YAML text and the 1-based line of the anchor in it (0 when not found).
std::pair<std::string, int> Mutate(const ErrorCase& c) {
  std::vector<std::string> lines =
      SplitLines(ReadText(SourcePath("grippers/default/gripper.yaml")));
  std::string out;
  bool replaced = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!replaced && lines[i].find(c.find) != std::string::npos) {
      out += c.replacement.empty() ? "" : c.replacement + "\n";
      i += c.lines - 1;
      replaced = true;
      continue;
    }
    out += lines[i] + "\n";
  }
  if (!replaced) return {"", 0};
  const std::string anchor = c.anchor.empty() ? SplitLines(c.replacement).at(0) : c.anchor;
  const std::vector<std::string> mutated = SplitLines(out);
  for (size_t i = 0; i < mutated.size(); ++i) {
    if (mutated[i].find(anchor) != std::string::npos) return {out, static_cast<int>(i) + 1};
  }
  return {out, 0};
}

// A folder with the default meshes, a garbage "mesh", a contact face with flipped winding and
// one far too small to sample.
void WriteMeshes(const ScopedTempDir& dir) {
  for (const char* file : {"finger_negative_body.stl", "finger_negative_contact.stl",
                           "finger_positive_body.stl", "finger_positive_contact.stl"}) {
    std::filesystem::copy_file(SourcePath(std::string("grippers/default/") + file), dir.File(file));
  }
  std::ofstream(dir.File("garbage.stl")) << "solid garbage\nnot a facet\nendsolid\n";
  const FingerSpec& positive = DefaultGripper().spec().fingers[1];
  ASSERT_TRUE(SaveMeshStl(dir.File("flipped_contact.stl"), FlipWinding(positive.contact)).ok());
  TriangleMesh tiny;  // 0.5 mm square at the groove bottom (y = 0.01), normal -y.
  tiny.vertices.resize(3, 4);
  tiny.vertices << 0, 0, 0.0005, 0.0005, 0.01, 0.01, 0.01, 0.01, 0, 0.0005, 0.0005, 0;
  tiny.triangles = {{0, 2, 1}, {0, 3, 2}};
  ASSERT_LT(TriangleNormal(tiny, 0).y(), 0.0);
  ASSERT_TRUE(SaveMeshStl(dir.File("tiny_contact.stl"), tiny).ok());
}

class GripperYamlErrorTest : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(GripperYamlErrorTest, NamesFileLineAndField) {
  const ErrorCase& c = GetParam();
  const ScopedTempDir dir;
  WriteMeshes(dir);
  const auto [yaml, line] = Mutate(c);
  ASSERT_FALSE(yaml.empty()) << "no line contains '" << c.find << "'";
  ASSERT_GT(line, 0) << "no line contains the anchor";
  std::ofstream(dir.File("gripper.yaml")) << yaml;

  const auto model = LoadGripper(dir.File("gripper.yaml"));

  EXPECT_THAT(model,
              StatusIs(c.code, HasSubstr(absl::StrCat(dir.File("gripper.yaml"), ":", line, ":"))))
      << yaml;
  if (!c.field.empty()) {
    EXPECT_THAT(model, StatusIs(c.code, HasSubstr(absl::StrCat("field '", c.field, "'"))));
  }
  if (!c.detail.empty()) {
    EXPECT_THAT(model, StatusIs(c.code, HasSubstr(c.detail)));
  }
}

const ErrorCase kCases[] = {
    // Missing required fields: the error points at the enclosing mapping.
    {.name = "MissingFormatVersion",
     .find = "format_version:",
     .replacement = "",
     .field = "format_version",
     .anchor = "name: default"},
    {.name = "MissingName",
     .find = "name: default",
     .replacement = "",
     .field = "name",
     .anchor = "format_version"},
    {.name = "MissingWidth",
     .find = "width:",
     .replacement = "",
     .field = "width",
     .anchor = "format_version",
     .lines = 5},
    {.name = "MissingWidthMin",
     .find = "min: 0.010",
     .replacement = "",
     .field = "width.min",
     .anchor = "max: 0.030"},
    {.name = "MissingWidthInitial",
     .find = "initial: 0.020",
     .replacement = "",
     .field = "width.initial",
     .anchor = "min: 0.010"},
    {.name = "MissingFingerSide",
     .find = "side: positive",
     .replacement = "",
     .field = "fingers[1].side",
     .anchor = "name: right"},
    {.name = "MissingFingerContact",
     .find = "contact: finger_positive",
     .replacement = "",
     .field = "fingers[1].contact",
     .anchor = "name: right"},
    {.name = "MissingBoxSize",
     .find = "box: {size",
     .replacement = "    box: {xyz: [0, 0, -0.060]}",
     .field = "palm[0].box.size"},
    {.name = "MissingCylinderRadius",
     .find = "cylinder: {radius",
     .replacement = "    cylinder: {length: 0.040, xyz: [0, 0, -0.095]}",
     .field = "wrist[0].cylinder.radius"},
    {.name = "PalmEntryWithoutShape",
     .find = "box: {size",
     .replacement = "",
     .field = "palm[0]",
     .anchor = "name: body"},
    {.name = "WristEntryWithoutCylinder",
     .find = "cylinder: {radius",
     .replacement = "",
     .field = "wrist[0]",
     .anchor = "name: adapter"},
    // Unknown fields (typos) anywhere.
    {.name = "UnknownTopLevelField", .find = "units: m", .replacement = "unit: m", .field = "unit"},
    {.name = "UnknownWidthField",
     .find = "initial: 0.020",
     .replacement = "  intial: 0.020",
     .field = "width.intial"},
    {.name = "UnknownFingerField",
     .find = "contact: finger_negative",
     .replacement = "    contcat: finger_negative_contact.stl",
     .field = "fingers[0].contcat"},
    {.name = "UnknownBoxField",
     .find = "box: {size",
     .replacement = "    box: {size: [0.050, 0.070, 0.030], xzy: [0, 0, -0.060]}",
     .field = "palm[0].box.xzy"},
    {.name = "UnknownFlangeField",
     .find = "flange:",
     .replacement = "flange: {xyz: [0, 0, -0.115], rpy: [0, 0, 0], ryp: [0, 0, 0]}",
     .field = "flange.ryp"},
    // Wrong types.
    {.name = "FormatVersionNotANumber",
     .find = "format_version:",
     .replacement = "format_version: one",
     .field = "format_version"},
    {.name = "UnsupportedFormatVersion",
     .find = "format_version:",
     .replacement = "format_version: 2",
     .field = "format_version",
     .detail = "version 2"},
    {.name = "NameWithSpaces",
     .find = "name: default",
     .replacement = "name: my gripper",
     .field = "name"},
    {.name = "WidthMinNotANumber",
     .find = "min: 0.010",
     .replacement = "  min: small",
     .field = "width.min",
     .detail = "small"},
    {.name = "WidthIsAList",
     .find = "width:",
     .replacement = "width: [0.01, 0.03, 0.02]",
     .field = "width",
     .lines = 5},
    {.name = "SideIsAList",
     .find = "side: positive",
     .replacement = "    side: [positive]",
     .field = "fingers[1].side"},
    {.name = "BoxSizeIsANumber",
     .find = "box: {size",
     .replacement = "    box: {size: 0.05, xyz: [0, 0, -0.060]}",
     .field = "palm[0].box.size"},
    {.name = "BoxSizeHasTwoElements",
     .find = "box: {size",
     .replacement = "    box: {size: [0.05, 0.07], xyz: [0, 0, -0.060]}",
     .field = "palm[0].box.size"},
    {.name = "FlangeXyzElementNotANumber",
     .find = "flange:",
     .replacement = "flange: {xyz: [0, 0, minus], rpy: [0, 0, 0]}",
     .field = "flange.xyz"},
    {.name = "FingersIsAMapping",
     .find = "fingers:",
     .replacement = "fingers: {left: a}",
     .field = "fingers",
     .lines = 9},
    {.name = "PalmIsAMapping",
     .find = "palm:",
     .replacement = "palm: {box: 1}",
     .field = "palm",
     .lines = 3},
    {.name = "ContactSpacingNotANumber",
     .find = "contact_spacing:",
     .replacement = "  contact_spacing: fine",
     .field = "sampling.contact_spacing"},
    // Non-finite numbers.
    {.name = "WidthMaxNaN",
     .find = "max: 0.030",
     .replacement = "  max: .nan",
     .field = "width.max"},
    {.name = "WidthMaxInfinite",
     .find = "max: 0.030",
     .replacement = "  max: .inf",
     .field = "width.max"},
    {.name = "FlangeXyzInfinite",
     .find = "flange:",
     .replacement = "flange: {xyz: [0, 0, -.inf], rpy: [0, 0, 0]}",
     .field = "flange.xyz"},
    {.name = "FlangeRpyNaN",
     .find = "flange:",
     .replacement = "flange: {xyz: [0, 0, -0.115], rpy: [0, .nan, 0]}",
     .field = "flange.rpy"},
    {.name = "CylinderRadiusNaN",
     .find = "cylinder: {radius",
     .replacement = "    cylinder: {radius: .nan, length: 0.040, xyz: [0, 0, -0.095]}",
     .field = "wrist[0].cylinder.radius"},
    // Values out of range.
    {.name = "MinAboveInitial",
     .find = "min: 0.010",
     .replacement = "  min: 0.025",
     .field = "width",
     .detail = "min=0.025"},
    {.name = "InitialAboveMax",
     .find = "initial: 0.020",
     .replacement = "  initial: 0.035",
     .field = "width",
     .anchor = "min: 0.010",
     .detail = "initial=0.035"},
    {.name = "MinNotPositive", .find = "min: 0.010", .replacement = "  min: 0", .field = "width"},
    {.name = "MaxOverOneMetreWithoutMillimetreUnits",
     .find = "max: 0.030",
     .replacement = "  max: 30",
     .field = "width.max",
     .detail = "units: mm"},
    {.name = "ReferenceNotPositive",
     .find = "reference: 0.020",
     .replacement = "  reference: -0.02",
     .field = "width.reference"},
    {.name = "UnitsCentimetres",
     .find = "units: m",
     .replacement = "units: cm",
     .field = "units",
     .detail = "'cm'"},
    {.name = "GripNeitherExternalNorInternal",
     .find = "units: m",
     .replacement = "units: m\ngrip: inside",
     .field = "grip",
     .anchor = "grip:",
     .detail = "'inside'"},
    {.name = "InternalGripWithFacesForAnExternalOne",
     .find = "units: m",
     .replacement = "units: m\ngrip: internal",
     .field = "fingers[0].contact",
     .anchor = "contact: finger_negative",
     .detail = "an internal grip"},
    {.name = "BoxEdgeNegative",
     .find = "box: {size",
     .replacement = "    box: {size: [0.050, -0.070, 0.030], xyz: [0, 0, -0.060]}",
     .field = "palm[0].box.size"},
    {.name = "CylinderRadiusZero",
     .find = "cylinder: {radius",
     .replacement = "    cylinder: {radius: 0, length: 0.040, xyz: [0, 0, -0.095]}",
     .field = "wrist[0].cylinder"},
    {.name = "ContactSpacingTooLarge",
     .find = "contact_spacing:",
     .replacement = "  contact_spacing: 0.5",
     .field = "sampling.contact_spacing"},
    {.name = "ContactSpacingZero",
     .find = "contact_spacing:",
     .replacement = "  contact_spacing: 0",
     .field = "sampling.contact_spacing"},
    {.name = "ContactAllowanceNegative",
     .find = "contact_allowance:",
     .replacement = "  contact_allowance: -0.001",
     .field = "collision.contact_allowance"},
    // Frame.
    {.name = "FrameAxesNotOrthogonal",
     .find = "approach_axis:",
     .replacement = "  approach_axis: [0, 1, 1]",
     .field = "frame",
     .anchor = "jaw_axis"},
    {.name = "FrameAxisZero",
     .find = "jaw_axis:",
     .replacement = "  jaw_axis: [0, 0, 0]",
     .field = "frame"},
    {.name = "FrameOriginHasTwoElements",
     .find = "origin:",
     .replacement = "  origin: [0, 0]",
     .field = "frame.origin"},
    // Fingers.
    {.name = "ThreeFingers",
     .find = "contact: finger_positive",
     .replacement = "    contact: finger_positive_contact.stl\n  - {name: third, side: positive, "
                    "body: finger_positive_body.stl, contact: finger_positive_contact.stl}",
     .field = "fingers",
     .anchor = "name: left"},
    {.name = "OneFinger",
     .find = "name: right",
     .replacement = "",
     .field = "fingers",
     .anchor = "name: left",
     .lines = 4},
    {.name = "TwoFingersOnOneSide",
     .find = "side: positive",
     .replacement = "    side: negative  # the second one",
     .field = "fingers[1].side",
     .detail = "two fingers"},
    {.name = "SideNotNegativeOrPositive",
     .find = "side: positive",
     .replacement = "    side: up",
     .field = "fingers[1].side",
     .detail = "'up'"},
    // Meshes.
    {.name = "MissingMeshFile",
     .find = "contact: finger_positive",
     .replacement = "    contact: no_such_contact.stl",
     .field = "fingers[1].contact",
     .code = absl::StatusCode::kNotFound,
     .detail = "no_such_contact.stl"},
    {.name = "UnreadableMesh",
     .find = "body: finger_negative",
     .replacement = "    body: garbage.stl",
     .field = "fingers[0].body",
     .detail = "garbage.stl"},
    {.name = "ContactNormalsPointAwayFromTheGrasp",
     .find = "contact: finger_positive",
     .replacement = "    contact: flipped_contact.stl",
     .field = "fingers[1].contact",
     .detail = "winding"},
    {.name = "ContactFaceTooSmallToSample",
     .find = "contact: finger_positive",
     .replacement = "    contact: tiny_contact.stl",
     .field = "fingers[1].contact",
     .detail = "too small"},
    // Not YAML at all.
    {.name = "YamlSyntaxError",
     .find = "max: 0.030",
     .replacement = "  max: 0.030: 1",
     .field = "",
     .detail = "YAML syntax"},
};

INSTANTIATE_TEST_SUITE_P(AllFields, GripperYamlErrorTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<ErrorCase>& param) {
                           return param.param.name;
                         });

TEST(GripperYamlErrorsTest, TextThatIsNotAMappingIsInvalidArgumentNamingTheSource) {
  const MeshResolver resolver = [](const std::string&, double) -> absl::StatusOr<TriangleMesh> {
    return absl::NotFoundError("no meshes here");
  };

  const auto list = ParseGripperYaml("- a\n- b\n", "rpc:gripper_yaml", resolver);

  EXPECT_THAT(list, StatusIs(kInvalid, HasSubstr("rpc:gripper_yaml")));
  EXPECT_THAT(ParseGripperYaml("", "empty.yaml", resolver),
              StatusIs(kInvalid, HasSubstr("empty.yaml")));
}

TEST(GripperYamlErrorsTest, ResolverErrorsKeepTheirCodeAndNameTheField) {
  const MeshResolver resolver = [](const std::string& path,
                                   double) -> absl::StatusOr<TriangleMesh> {
    return absl::NotFoundError(absl::StrCat("no mesh '", path, "' in this request"));
  };
  const std::string yaml = ReadText(SourcePath("grippers/default/gripper.yaml"));
  const std::vector<std::string> lines = SplitLines(yaml);
  const auto body_line = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
    return l.find("body: finger_negative_body.stl") != std::string::npos;
  });
  ASSERT_NE(body_line, lines.end());

  const auto spec = ParseGripperYaml(yaml, "rpc:gripper_yaml", resolver);

  EXPECT_THAT(
      spec,
      StatusIs(absl::StatusCode::kNotFound,
               HasSubstr(absl::StrCat("rpc:gripper_yaml:", body_line - lines.begin() + 1, ":"))));
  EXPECT_THAT(spec, StatusIs(absl::StatusCode::kNotFound, HasSubstr("field 'fingers[0].body'")));
  EXPECT_THAT(spec, StatusIs(absl::StatusCode::kNotFound,
                             HasSubstr("no mesh 'finger_negative_body.stl' in this request")));
}

}  // namespace
}  // namespace fitgrasp
