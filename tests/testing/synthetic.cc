#include "tests/testing/synthetic.h"

#include <cstdio>
#include <cstdlib>
#include <random>

#include "core/geometry/mesh_primitives.h"
#include "core/geometry/mesh_sampling.h"
#include "core/gripper/gripper_yaml.h"

namespace fitgrasp::testing {

std::string SourcePath(const std::string& relative) {
  const char* root = std::getenv("FITGRASP_SOURCE_ROOT");
#ifdef FITGRASP_SOURCE_ROOT
  if (root == nullptr) root = FITGRASP_SOURCE_ROOT;
#endif
  return std::string(root == nullptr ? "." : root) + "/" + relative;
}

const GripperModel& DefaultGripper() {
  static const GripperModel* model = [] {
    auto loaded = LoadGripper(SourcePath("grippers/default/gripper.yaml"));
    if (!loaded.ok()) {
      std::fprintf(stderr, "default gripper: %s\n", std::string(loaded.status().message()).c_str());
      std::abort();
    }
    return new GripperModel(*std::move(loaded));
  }();
  return *model;
}

TriangleMesh CylinderAlongX(double radius, double length, int segments) {
  const std::vector<Eigen::Vector2d> profile = {
      {0.0, -0.5 * length}, {radius, -0.5 * length}, {radius, 0.5 * length}, {0.0, 0.5 * length}};
  TriangleMesh along_z = *RevolveProfile(profile, segments);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return TransformMesh(along_z, X);
}

PointCloud SampleMesh(const TriangleMesh& mesh, double spacing, const Eigen::Isometry3d& X_CM,
                      uint64_t seed) {
  PointCloud cloud = *SampleMeshSurface(mesh, {.spacing = spacing, .seed = seed});
  cloud.points = (X_CM.linear() * cloud.points).colwise() + X_CM.translation();
  cloud.normals = X_CM.linear() * cloud.normals;
  return cloud;
}

PointCloud SlabFaces(double separation, double size, double spacing) {
  const TriangleMesh slab = MakeBoxMesh(Eigen::Vector3d(size, separation, size));
  PointCloud all = SampleMesh(slab, spacing);
  std::vector<int> keep;
  for (int i = 0; i < all.size(); ++i) {
    if (std::abs(all.normals(1, i)) > 0.99) keep.push_back(i);
  }
  return SelectPoints(all, keep);
}

GripperModel FlatPadGripper(double min_width, double max_width, double width, double pad) {
  GripperSpec spec;
  spec.name = "flat_pads";
  spec.min_width = min_width;
  spec.max_width = max_width;
  spec.initial_width = width;
  spec.reference_width = width;
  spec.contact_spacing = 0.0015;
  for (int f = 0; f < 2; ++f) {
    const double side = f == 0 ? -1.0 : 1.0;
    FingerSpec& finger = spec.fingers[f];
    finger.name = f == 0 ? "left" : "right";
    finger.side = static_cast<int>(side);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0, side * (0.5 * width + 0.005), 0);
    finger.body = TransformMesh(MakeBoxMesh(Eigen::Vector3d(pad, 0.01, pad)), X);
    // The inner face: a square at y = side·width/2 with its normal toward the grasp (−side·y).
    const double h = 0.5 * pad;
    const double y = side * 0.5 * width;
    TriangleMesh face;
    face.vertices.resize(3, 4);
    face.vertices << -h, h, h, -h, y, y, y, y, -h, -h, h, h;
    face.triangles = {{0, 1, 2}, {0, 2, 3}};  // Normal −y.
    if (side < 0) face = FlipWinding(face);
    finger.contact = face;
  }
  auto model = GripperModel::Create(spec);
  if (!model.ok()) {
    std::fprintf(stderr, "flat pad gripper: %s\n", std::string(model.status().message()).c_str());
    std::abort();
  }
  return *std::move(model);
}

PointCloud Perturb(const PointCloud& cloud, double sigma, double drop_fraction, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<int> keep;
  for (int i = 0; i < cloud.size(); ++i) {
    if (uniform(rng) >= drop_fraction) keep.push_back(i);
  }
  PointCloud out = SelectPoints(cloud, keep);
  if (sigma > 0.0) {
    for (int i = 0; i < out.size(); ++i) {
      for (int a = 0; a < 3; ++a) out.points(a, i) += noise(rng);
    }
  }
  return out;
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& translation, const Eigen::Vector3d& rotation_vector) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double angle = rotation_vector.norm();
  if (angle > 0) X.linear() = Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
  X.translation() = translation;
  return X;
}

}  // namespace fitgrasp::testing
