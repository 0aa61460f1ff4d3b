#include "tests/testing/synthetic.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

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

PointCloud BoxOnTable(double half_x, double half_y, double top_z, uint64_t seed,
                      double side_noise) {
  const double table_z = 0.5, step = 0.001;
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 0.0008);
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -0.06; x <= 0.06; x += step) {
    for (double y = -0.05; y <= 0.05; y += step) {
      const bool on_box = std::abs(x) <= half_x && std::abs(y) <= half_y;
      p.emplace_back(x, y, (on_box ? top_z : table_z) + noise(random));
      n.emplace_back(0.0, 0.0, -1.0);
    }
  }
  if (side_noise > 0.0) {
    std::normal_distribution<double> across(0.0, side_noise);
    for (double x = -half_x; x <= half_x; x += step) {
      for (double z = top_z + step; z < table_z; z += step) {
        for (const double side : {-1.0, 1.0}) {
          p.emplace_back(x, side * half_y + across(random), z);
          n.emplace_back(0.0, side, 0.0);
        }
      }
    }
  }
  PointCloud cloud = CloudFrom(p, n);
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  return cloud;
}

PointCloud FlatBarOnTable() { return BoxOnTable(0.030, 0.010, 0.494, 5); }

PointCloud JitteredHeightField(double half_size, double spacing, double depth_sigma, uint64_t seed,
                               const std::function<std::optional<double>(double, double)>& z) {
  std::mt19937 rng(static_cast<uint32_t>(seed));
  std::normal_distribution<double> depth(0.0, depth_sigma);
  std::uniform_real_distribution<double> jitter(-0.2 * spacing, 0.2 * spacing);
  std::vector<Eigen::Vector3d> p, n;
  for (double x0 = -half_size + 0.00031; x0 <= half_size; x0 += spacing) {
    for (double y0 = -half_size + 0.00017; y0 <= half_size; y0 += spacing) {
      const double x = x0 + jitter(rng), y = y0 + jitter(rng);
      const std::optional<double> height = z(x, y);
      if (!height) continue;
      p.emplace_back(x, y, *height + depth(rng));
      n.emplace_back(0.0, 0.0, -1.0);
    }
  }
  PointCloud cloud = CloudFrom(p, n);
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  return cloud;
}

PointCloud WasherOnTable(double thickness, double bore_radius, double outer_radius, uint64_t seed) {
  return JitteredHeightField(0.1, 0.0009, 0.0009, seed, [&](double x, double y) {
    const double r = std::hypot(x, y);
    return 0.5 - (r >= bore_radius && r <= outer_radius ? thickness : 0.0);
  });
}

PointCloud TableOnly(double table_z, double spacing) {
  PointCloud cloud;
  const int n = static_cast<int>(std::round(0.2 / spacing)) + 1;
  cloud.points.resize(3, n * n);
  cloud.normals.resize(3, n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      cloud.points.col(i * n + j) =
          Eigen::Vector3d(-0.1 + i * spacing, -0.1 + j * spacing, table_z);
      cloud.normals.col(i * n + j) = -Eigen::Vector3d::UnitZ();
    }
  }
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  return cloud;
}

BinModel BinOnTable(double table_z) {
  BinModel bin;
  bin.inner_size = {0.25, 0.25};
  bin.X_CB = Pose({0.0, 0.0, table_z}, {M_PI, 0, 0});
  return bin;
}

PointCloud ShaftOnTable(double radius, double table_z, double spacing) {
  const PointCloud table = TableOnly(table_z, spacing);
  const Eigen::Isometry3d X_CO = Pose({0.0, 0.0, table_z - radius}, {0, 0, 0});
  const PointCloud shaft = SampleMesh(CylinderAlongX(radius, 0.08), spacing, X_CO);
  std::vector<Eigen::Vector3d> p, n;
  for (int i = 0; i < table.size(); ++i) {
    const Eigen::Vector3d q = table.points.col(i);
    // The shaft hides the table strip under it.
    if (std::abs(q.x()) <= 0.04 && std::abs(q.y()) < radius) continue;
    p.push_back(q);
    n.push_back(table.normals.col(i));
  }
  for (int i = 0; i < shaft.size(); ++i) {
    const Eigen::Vector3d q = shaft.points.col(i);
    if (shaft.normals.col(i).dot(-q) <= 0.0) continue;  // Faces away from the camera.
    p.push_back(q);
    n.push_back(shaft.normals.col(i));
  }
  PointCloud cloud = CloudFrom(p, n);
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  return cloud;
}

PointCloud CloudFrom(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& n) {
  PointCloud cloud;
  cloud.points.resize(3, static_cast<Eigen::Index>(p.size()));
  cloud.normals.resize(3, static_cast<Eigen::Index>(n.size()));
  for (size_t i = 0; i < p.size(); ++i) cloud.points.col(static_cast<Eigen::Index>(i)) = p[i];
  for (size_t i = 0; i < n.size(); ++i) cloud.normals.col(static_cast<Eigen::Index>(i)) = n[i];
  return cloud;
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& translation, const Eigen::Vector3d& rotation_vector) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double angle = rotation_vector.norm();
  if (angle > 0) X.linear() = Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
  X.translation() = translation;
  return X;
}

}  // namespace fitgrasp::testing
