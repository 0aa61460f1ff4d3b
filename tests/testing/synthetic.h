#pragma once

// Synthetic scenes and grippers for tests: analytic shapes with known optima.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"
#include "core/geometry/triangle_mesh.h"
#include "core/gripper/gripper_model.h"
#include "core/planning/bin_model.h"

namespace fitgrasp::testing {

/// Path of a file in the source tree (tests get FITGRASP_SOURCE_ROOT from CMake).
std::string SourcePath(const std::string& relative);

/// The shipped default gripper (grippers/default/gripper.yaml); aborts if it does not load.
const GripperModel& DefaultGripper();

/// A closed cylinder mesh of `radius` and `length` with its axis along x, centred at the origin.
TriangleMesh CylinderAlongX(double radius, double length, int segments = 96);

/// Surface samples (with outward normals) of `mesh` at `spacing`, mapped by X_CM.
PointCloud SampleMesh(const TriangleMesh& mesh, double spacing,
                      const Eigen::Isometry3d& X_CM = Eigen::Isometry3d::Identity(),
                      uint64_t seed = 3);

/// Two parallel square plates at y = ±separation/2 (faces toward each other are the object's
/// outside: a slot between two walls is NOT this; this is a slab of thickness `separation`),
/// side `size`, sampled at `spacing`: the outward faces of a slab, normals ±y.
PointCloud SlabFaces(double separation, double size, double spacing);

/// A gripper whose contact surfaces are flat square pads of side `pad` facing each other at
/// y = ±width/2 (reference width = initial width = `width`), range [min_width, max_width].
GripperModel FlatPadGripper(double min_width, double max_width, double width, double pad = 0.02);

/// Adds N(0, sigma) noise along each axis and drops a `drop_fraction` of the points at random.
PointCloud Perturb(const PointCloud& cloud, double sigma, double drop_fraction, uint64_t seed);

/// A cloud of points `p` with normals `n` (same length), in the frame it is given in.
PointCloud CloudFrom(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& n);

/// What a camera at the origin looking down +z sees of a 20 mm shaft (radius `radius`, along x,
/// 80 mm long) lying on a table at z = `table_z`: the table plane (0.2 m square) and the shaft's
/// upper half, sampled at `spacing`, normals toward the camera, sensor origin set.
PointCloud ShaftOnTable(double radius = 0.010, double table_z = 0.5, double spacing = 0.001);

/// What a camera at the origin looking down +z sees of a box on a table at z = 0.5 (|x| <= half_x,
/// |y| <= half_y, its top face at top_z < 0.5): the table around it and the box's top face, with
/// 0.8 mm of depth noise (the simulated bins' stereo noise at 0.65 m) drawn from `seed`. With
/// side_noise > 0 also its two faces at y = ±half_y (as cameras either side would see them), with
/// that much noise across them. Sensor origin set.
PointCloud BoxOnTable(double half_x, double half_y, double top_z, uint64_t seed,
                      double side_noise = 0.0);

/// BoxOnTable of a 60 x 20 x 6 mm flat bar lying along x (its sides hidden).
PointCloud FlatBarOnTable();

/// Points on a grid of `spacing` over |x|, |y| <= half_size (shifted 0.31 and 0.17 mm off the
/// lattice, each jittered by up to 0.2 spacing), at height `z(x, y)` (nullopt: no point there)
/// plus N(0, depth_sigma) depth noise: what a camera at the origin looking down +z sees of a
/// height field. Normals -z, sensor origin set; every random draw from `seed`.
PointCloud JitteredHeightField(double half_size, double spacing, double depth_sigma, uint64_t seed,
                               const std::function<std::optional<double>(double, double)>& z);

/// What a camera at the origin looking down +z sees of a washer lying flat on a table at z = 0.5
/// (BinOnTable's floor), centred on the z axis: the table (0.2 m square) and, for bore_radius <=
/// r <= outer_radius, the washer's top face `thickness` above it, on a 0.9 mm grid with 0.9 mm
/// of depth noise (the simulated bins' at 0.65 m) drawn from `seed`. outer_radius 0: the table
/// alone. Normals -z, sensor origin set.
PointCloud WasherOnTable(double thickness, double bore_radius, double outer_radius, uint64_t seed);

/// Only the table of ShaftOnTable: nothing a 10-30 mm jaw can grasp.
PointCloud TableOnly(double table_z = 0.5, double spacing = 0.001);

/// A 0.25 m square bin whose floor is that table (+z_B toward the camera): with TableOnly, an
/// empty bin.
BinModel BinOnTable(double table_z = 0.5);

/// Rigid transform from a translation and a rotation vector (axis·angle, rad).
Eigen::Isometry3d Pose(const Eigen::Vector3d& translation, const Eigen::Vector3d& rotation_vector);

}  // namespace fitgrasp::testing
