#include "core/gripper/gripper_yaml.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_primitives.h"
#include "core/geometry/nearest_neighbor_index.h"
#include "tests/core/geometry/scoped_temp_dir.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::fitgrasp::testing::DefaultGripper;
using ::fitgrasp::testing::IsOk;
using ::fitgrasp::testing::ScopedTempDir;
using ::fitgrasp::testing::SourcePath;
using ::fitgrasp::testing::StatusIs;
using ::testing::HasSubstr;

// Meshes go through binary STL (float32): coordinates below 0.2 m come back within 2e-8 m.
constexpr double kStlTolerance = 1e-7;  // m
constexpr double kPoseTolerance = 1e-9;
constexpr double kSameFileTolerance = 1e-15;  // m: the same STL file read twice.

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// Largest distance from a vertex of `a` to the nearest vertex of `b`, both ways.
double MeshDistance(const TriangleMesh& a, const TriangleMesh& b) {
  double worst = 0.0;
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    const NearestNeighborIndex index(to->vertices);
    for (int i = 0; i < from->num_vertices(); ++i) {
      worst = std::max(worst, std::sqrt(index.Nearest(from->vertices.col(i)).distance_squared));
    }
  }
  return worst;
}

// Largest distance from a point of `a` to the nearest point of `b` (3xN each).
double PointSetDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  const NearestNeighborIndex index(b);
  double worst = 0.0;
  for (int i = 0; i < a.cols(); ++i) {
    worst = std::max(worst, std::sqrt(index.Nearest(a.col(i)).distance_squared));
  }
  return worst;
}

// Expects `actual` to describe the same gripper as `expected`, meshes within `mesh_tolerance`.
void ExpectSameSpec(const GripperSpec& actual, const GripperSpec& expected, double mesh_tolerance) {
  EXPECT_EQ(actual.name, expected.name);
  EXPECT_NEAR(actual.min_width, expected.min_width, 1e-12);
  EXPECT_NEAR(actual.max_width, expected.max_width, 1e-12);
  EXPECT_NEAR(actual.initial_width, expected.initial_width, 1e-12);
  EXPECT_NEAR(actual.reference_width, expected.reference_width, 1e-12);
  EXPECT_NEAR(actual.contact_spacing, expected.contact_spacing, 1e-12);
  EXPECT_NEAR(actual.contact_allowance, expected.contact_allowance, 1e-12);
  EXPECT_TRUE(actual.X_GT.isApprox(expected.X_GT, kPoseTolerance));
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(actual.fingers[f].name, expected.fingers[f].name);
    EXPECT_EQ(actual.fingers[f].side, expected.fingers[f].side);
    EXPECT_LT(MeshDistance(actual.fingers[f].body, expected.fingers[f].body), mesh_tolerance);
    EXPECT_LT(MeshDistance(actual.fingers[f].contact, expected.fingers[f].contact), mesh_tolerance);
    EXPECT_EQ(actual.fingers[f].contact.num_triangles(),
              expected.fingers[f].contact.num_triangles());
  }
  ASSERT_EQ(actual.palm_boxes.size(), expected.palm_boxes.size());
  for (size_t i = 0; i < expected.palm_boxes.size(); ++i) {
    EXPECT_EQ(actual.palm_boxes[i].name, expected.palm_boxes[i].name);
    EXPECT_TRUE(actual.palm_boxes[i].size.isApprox(expected.palm_boxes[i].size, kPoseTolerance));
    EXPECT_TRUE(actual.palm_boxes[i].X_GB.isApprox(expected.palm_boxes[i].X_GB, kPoseTolerance));
  }
  ASSERT_EQ(actual.wrist_cylinders.size(), expected.wrist_cylinders.size());
  for (size_t i = 0; i < expected.wrist_cylinders.size(); ++i) {
    const GripperCylinder& a = actual.wrist_cylinders[i];
    const GripperCylinder& e = expected.wrist_cylinders[i];
    EXPECT_EQ(a.name, e.name);
    EXPECT_NEAR(a.radius, e.radius, 1e-12);
    EXPECT_NEAR(a.length, e.length, 1e-12);
    EXPECT_TRUE(a.X_GC.isApprox(e.X_GC, kPoseTolerance));
  }
}

TEST(GripperYamlTest, DefaultGripperLoadsAsDocumented) {
  const auto model = LoadGripper(SourcePath("grippers/default/gripper.yaml"));

  ASSERT_THAT(model, IsOk());
  EXPECT_EQ(model->name(), "default");
  EXPECT_DOUBLE_EQ(model->min_width(), 0.010);
  EXPECT_DOUBLE_EQ(model->max_width(), 0.030);
  EXPECT_DOUBLE_EQ(model->initial_width(), 0.020);
  EXPECT_EQ(model->num_levels(), 4);
  ASSERT_EQ(model->spec().palm_boxes.size(), 1u);
  EXPECT_TRUE(model->spec().palm_boxes[0].size.isApprox(Eigen::Vector3d(0.05, 0.07, 0.03)));
  ASSERT_EQ(model->spec().wrist_cylinders.size(), 1u);
  EXPECT_DOUBLE_EQ(model->spec().wrist_cylinders[0].radius, 0.025);
  EXPECT_TRUE(model->spec().X_GT.translation().isApprox(Eigen::Vector3d(0, 0, -0.115)));
}

TEST(GripperYamlTest, FlatPadGripperLoadsFromItsFolderWithItsPlannerDefaults) {
  const auto model = LoadGripper(SourcePath("grippers/flat_pad"));  // The folder, not the file.

  ASSERT_THAT(model, IsOk());
  EXPECT_EQ(model->name(), "flat_pad");
  EXPECT_DOUBLE_EQ(model->min_width(), 0.010);
  EXPECT_DOUBLE_EQ(model->max_width(), 0.030);
  // The pads are planes at |y| = width / 2 facing each other.
  for (int f = 0; f < 2; ++f) {
    const TriangleMesh& pad = model->spec().fingers[f].contact;
    const double side = f == 0 ? -1.0 : 1.0;
    for (int v = 0; v < pad.num_vertices(); ++v)
      EXPECT_NEAR(pad.vertices(1, v), side * 0.010, 1e-7);
  }
  const auto& defaults = model->spec().planner_defaults;
  ASSERT_EQ(defaults.size(), 7u);
  EXPECT_EQ(defaults[0].name, "side_completion");
  EXPECT_DOUBLE_EQ(defaults[0].value, 1.0);
  EXPECT_THAT(defaults[0].where, HasSubstr("grippers/flat_pad/gripper.yaml:"));
  EXPECT_EQ(defaults[3].name, "seat_fingers");
  EXPECT_DOUBLE_EQ(defaults[3].value, 1.0);
  EXPECT_EQ(defaults[4].name, "align_pads");
  EXPECT_DOUBLE_EQ(defaults[4].value, 1.0);
  EXPECT_EQ(defaults[6].name, "free_translation_slide_step");
  EXPECT_DOUBLE_EQ(defaults[6].value, 0.0);
}

TEST(GripperYamlTest, BoreGripperIsAnInternalGripThatApproachesClosed) {
  const auto bore = LoadGripper(SourcePath("grippers/bore"));
  const GripperModel& external = DefaultGripper();

  ASSERT_THAT(bore, IsOk());
  EXPECT_EQ(bore->grip(), GripKind::kInternal);
  EXPECT_EQ(bore->release_sign(), -1.0);
  EXPECT_EQ(external.grip(), GripKind::kExternal);
  EXPECT_EQ(external.release_sign(), 1.0);
  // The blades' contact faces point out of the grasp, toward a bore wall.
  for (int f = 0; f < 2; ++f) {
    const ContactSamples& samples = bore->contact_samples(0);
    double outward = 0.0;
    int n = 0;
    for (int i = 0; i < samples.size(); ++i) {
      if (samples.side(i) != bore->spec().fingers[f].side) continue;
      outward += bore->spec().fingers[f].side * samples.n_G(1, i);
      ++n;
    }
    ASSERT_GT(n, 0);
    EXPECT_GT(outward / n, 0.5) << "finger " << f;
  }
  // Released for the approach: closed for the bore gripper, opened for the default one, by
  // 2 x clearance, never past the stroke.
  EXPECT_NEAR(bore->ApproachWidth(0.016, 0.002), 0.012, 1e-12);
  EXPECT_NEAR(bore->ApproachWidth(0.010, 0.002), 0.008, 1e-12);  // d_min = 8 mm.
  EXPECT_NEAR(external.ApproachWidth(0.020, 0.002), 0.024, 1e-12);
  EXPECT_NEAR(external.ApproachWidth(0.029, 0.002), 0.030, 1e-12);  // d_max = 30 mm.
  EXPECT_NEAR(external.ApproachWidth(0.020, 0.0), 0.020, 1e-12);
  const auto& defaults = bore->spec().planner_defaults;
  EXPECT_TRUE(
      std::any_of(defaults.begin(), defaults.end(), [](const GripperSpec::PlannerDefault& d) {
        return d.name == "free_rotation_spin_step" && d.value > 0.0;
      }));
}

TEST(GripperYamlTest, SaveThenLoadKeepsAnInternalGrip) {
  const ScopedTempDir dir;
  const auto bore = LoadGripper(SourcePath("grippers/bore"));
  ASSERT_THAT(bore, IsOk());

  ASSERT_THAT(SaveGripper(bore->spec(), dir.File("copy")), IsOk());
  const auto copy = LoadGripper(dir.File("copy"));

  ASSERT_THAT(copy, IsOk());
  EXPECT_EQ(copy->grip(), GripKind::kInternal);
}

TEST(GripperYamlTest, PlannerDefaultsKeepFileOrderAndRefuseNonNumbers) {
  const MeshResolver resolver = [](const std::string& path,
                                   double) -> absl::StatusOr<TriangleMesh> {
    const GripperSpec& d = DefaultGripper().spec();
    return path == "nb"   ? d.fingers[0].body
           : path == "nc" ? d.fingers[0].contact
           : path == "pb" ? d.fingers[1].body
                          : d.fingers[1].contact;
  };
  const std::string base =
      "format_version: 1\nname: g\nwidth: {min: 0.01, max: 0.03, initial: 0.015}\n"
      "fingers:\n  - {side: negative, body: nb, contact: nc}\n"
      "  - {side: positive, body: pb, contact: pc}\n";

  const auto spec =
      ParseGripperYaml(base + "planner:\n  clusters: 3\n  max_grasps: 4\n", "g.yaml", resolver);
  const auto bad = ParseGripperYaml(base + "planner:\n  clusters: many\n", "g.yaml", resolver);

  ASSERT_THAT(spec, IsOk());
  ASSERT_EQ(spec->planner_defaults.size(), 2u);
  EXPECT_EQ(spec->planner_defaults[0].name, "clusters");
  EXPECT_EQ(spec->planner_defaults[1].name, "max_grasps");
  EXPECT_DOUBLE_EQ(spec->planner_defaults[1].value, 4.0);
  EXPECT_EQ(spec->planner_defaults[0].where, "g.yaml:8:3");
  EXPECT_THAT(bad, StatusIs(absl::StatusCode::kInvalidArgument,
                            HasSubstr("g.yaml:8:13: field 'planner.clusters'")));
}

TEST(GripperYamlTest, SaveThenLoadGivesTheSameGripper) {
  const ScopedTempDir dir;
  const GripperModel& original = DefaultGripper();

  ASSERT_THAT(SaveGripper(original.spec(), dir.File("copy")), IsOk());
  const auto copy = LoadGripper(dir.File("copy/gripper.yaml"));

  ASSERT_THAT(copy, IsOk());
  ExpectSameSpec(copy->spec(), original.spec(), kStlTolerance);
  ASSERT_EQ(copy->num_levels(), original.num_levels());
  for (int level = 0; level < original.num_levels(); ++level) {
    const ContactSamples& a = copy->contact_samples(level);
    const ContactSamples& b = original.contact_samples(level);
    ASSERT_EQ(a.size(), b.size()) << "level " << level;
    EXPECT_LT(PointSetDistance(a.p_GP, b.p_GP), kStlTolerance) << "level " << level;
    EXPECT_EQ(a.side, b.side) << "level " << level;
  }
}

TEST(GripperYamlTest, SaveRoundTripKeepsRotatedPosesAndPalmMeshes) {
  const ScopedTempDir dir;
  GripperSpec spec = DefaultGripper().spec();
  spec.palm_boxes[0].X_GB.linear() =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  spec.wrist_cylinders[0].X_GC.linear() =
      Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  spec.X_GT.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  spec.palm_meshes.push_back(MakeBoxMesh(Eigen::Vector3d(0.01, 0.02, 0.03)));

  ASSERT_THAT(SaveGripper(spec, dir.File("rotated")), IsOk());
  const auto copy = LoadGripper(dir.File("rotated/gripper.yaml"));

  ASSERT_THAT(copy, IsOk());
  ExpectSameSpec(copy->spec(), spec, kStlTolerance);
  ASSERT_EQ(copy->spec().palm_meshes.size(), 1u);
  EXPECT_LT(MeshDistance(copy->spec().palm_meshes[0], spec.palm_meshes[0]), kStlTolerance);
}

// `spec` with every length multiplied by `scale`.
GripperSpec Scaled(const GripperSpec& spec, double scale) {
  GripperSpec out = spec;
  out.min_width *= scale;
  out.max_width *= scale;
  out.initial_width *= scale;
  out.reference_width *= scale;
  out.contact_spacing *= scale;
  out.contact_allowance *= scale;
  for (FingerSpec& f : out.fingers) {
    f.body = ScaleMesh(f.body, scale);
    f.contact = ScaleMesh(f.contact, scale);
  }
  for (GripperBox& b : out.palm_boxes) {
    b.size *= scale;
    b.X_GB.translation() *= scale;
  }
  for (GripperCylinder& c : out.wrist_cylinders) {
    c.radius *= scale;
    c.length *= scale;
    c.X_GC.translation() *= scale;
  }
  out.X_GT.translation() *= scale;
  return out;
}

TEST(GripperYamlTest, MillimetreUnitsScaleEveryLengthAndMesh) {
  const ScopedTempDir dir;
  const GripperSpec& spec = DefaultGripper().spec();
  ASSERT_THAT(SaveGripper(Scaled(spec, 1000.0), dir.File("mm")), IsOk());
  std::string yaml = ReadText(dir.File("mm/gripper.yaml"));
  const size_t units = yaml.find("units: m\n");
  ASSERT_NE(units, std::string::npos);
  WriteText(dir.File("mm/gripper.yaml"), yaml.replace(units, 9, "units: mm\n"));

  const auto loaded = LoadGripper(dir.File("mm/gripper.yaml"));

  ASSERT_THAT(loaded, IsOk());
  // Millimetre STL coordinates (< 200) carry float rounding of 1e-5 mm = 1e-8 m after scaling.
  ExpectSameSpec(loaded->spec(), spec, kStlTolerance);
  EXPECT_EQ(loaded->contact_samples(0).size(), DefaultGripper().contact_samples(0).size());
}

// `spec` (in G) redrawn in a CAD frame U: p_U = X_UG · p_G.
GripperSpec InFrame(const GripperSpec& spec, const Eigen::Isometry3d& X_UG) {
  GripperSpec out = spec;
  for (FingerSpec& f : out.fingers) {
    f.body = TransformMesh(f.body, X_UG);
    f.contact = TransformMesh(f.contact, X_UG);
  }
  for (GripperBox& b : out.palm_boxes) b.X_GB = X_UG * b.X_GB;
  for (GripperCylinder& c : out.wrist_cylinders) c.X_GC = X_UG * c.X_GC;
  out.X_GT = X_UG * out.X_GT;
  return out;
}

TEST(GripperYamlTest, FrameWithOtherAxesMapsMeshesAndPosesIntoG) {
  const ScopedTempDir dir;
  const GripperSpec& spec = DefaultGripper().spec();
  // U: the jaw opens along U's x, the approach is U's z, G's origin sits at `origin` in U.
  const Eigen::Vector3d origin(0.004, -0.002, 0.010);
  Eigen::Isometry3d X_UG = Eigen::Isometry3d::Identity();
  X_UG.linear().col(0) = Eigen::Vector3d(0, -1, 0);  // G's x = y × z in U.
  X_UG.linear().col(1) = Eigen::Vector3d(1, 0, 0);   // jaw_axis.
  X_UG.linear().col(2) = Eigen::Vector3d(0, 0, 1);   // approach_axis.
  X_UG.translation() = origin;
  ASSERT_THAT(SaveGripper(InFrame(spec, X_UG), dir.File("cad")), IsOk());
  WriteText(dir.File("cad/gripper.yaml"),
            ReadText(dir.File("cad/gripper.yaml")) +
                "frame: {jaw_axis: [1, 0, 0], approach_axis: [0, 0, 1], origin: [0.004, -0.002, "
                "0.010]}\n");

  const auto loaded = LoadGripper(dir.File("cad/gripper.yaml"));

  ASSERT_THAT(loaded, IsOk());
  ExpectSameSpec(loaded->spec(), spec, kStlTolerance);
  // Contact normals still point into the grasp (toward -side along y) once mapped into G.
  const ContactSamples& samples = loaded->contact_samples(0);
  EXPECT_GT((samples.n_G.row(1).transpose().array() * -samples.side.array()).minCoeff(), 0.0);
}

TEST(GripperYamlTest, ParseWithInMemoryMeshesNeedsNoFiles) {
  const std::string yaml = ReadText(SourcePath("grippers/default/gripper.yaml"));
  int calls = 0;
  const MeshResolver resolver = [&](const std::string& path, double unit_scale) {
    ++calls;
    return LoadMesh(SourcePath("grippers/default/" + path), unit_scale);
  };

  const auto spec = ParseGripperYaml(yaml, "rpc:gripper_yaml", resolver);

  ASSERT_THAT(spec, IsOk());
  EXPECT_EQ(calls, 4);  // Two meshes per finger.
  ExpectSameSpec(*spec, DefaultGripper().spec(), kSameFileTolerance);
  EXPECT_THAT(GripperModel::Create(*spec), IsOk());
}

TEST(GripperYamlTest, OptionalFieldsTakeTheirDocumentedDefaults) {
  const TriangleMesh pad = DefaultGripper().spec().fingers[1].contact;
  const MeshResolver resolver = [&](const std::string& path,
                                    double) -> absl::StatusOr<TriangleMesh> {
    const GripperSpec& d = DefaultGripper().spec();
    return path == "nb"   ? d.fingers[0].body
           : path == "nc" ? d.fingers[0].contact
           : path == "pb" ? d.fingers[1].body
                          : pad;
  };
  const std::string yaml =
      "format_version: 1\nname: minimal\nwidth: {min: 0.01, max: 0.03, initial: 0.015}\n"
      "fingers:\n  - {side: negative, body: nb, contact: nc}\n"
      "  - {side: positive, body: pb, contact: pc}\n";

  const auto spec = ParseGripperYaml(yaml, "minimal.yaml", resolver);

  ASSERT_THAT(spec, IsOk());
  EXPECT_DOUBLE_EQ(spec->reference_width, 0.015);  // = width.initial.
  EXPECT_EQ(spec->fingers[0].name, "negative");
  EXPECT_TRUE(spec->X_GT.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(spec->palm_boxes.empty() && spec->wrist_cylinders.empty());
  EXPECT_DOUBLE_EQ(spec->contact_spacing, 0.0015);
  EXPECT_DOUBLE_EQ(spec->contact_allowance, 0.001);
}

TEST(GripperYamlTest, ShippedGrippersLoadByNameAndUnknownNamesAreNotFound) {
  const auto by_name = LoadGripperByNameOrPath("flat_pad");
  const auto by_path = LoadGripperByNameOrPath(SourcePath("grippers/default/gripper.yaml"));
  const auto unknown = LoadGripperByNameOrPath("vacuum_cup");

  ASSERT_THAT(by_name, IsOk());
  EXPECT_EQ(by_name->name(), "flat_pad");
  ASSERT_THAT(by_path, IsOk());
  EXPECT_EQ(by_path->name(), "default");
  EXPECT_THAT(unknown, StatusIs(absl::StatusCode::kNotFound,
                                HasSubstr("unknown gripper 'vacuum_cup': no such file or folder")));
}

TEST(GripperYamlTest, MissingGripperFileIsNotFoundNamingIt) {
  const ScopedTempDir dir;

  const auto model = LoadGripper(dir.File("absent/gripper.yaml"));

  EXPECT_THAT(model,
              StatusIs(absl::StatusCode::kNotFound, HasSubstr(dir.File("absent/gripper.yaml"))));
}

}  // namespace
}  // namespace fitgrasp
