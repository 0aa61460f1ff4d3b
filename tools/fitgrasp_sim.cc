// fitgrasp-sim: builds a simulated bin-picking scene folder (docs/simulator.md).
//
//   fitgrasp-sim --out DIR [--objects N] [--seed S] [--clutter light|heavy]
//                [--ids ID,...] [--categories CAT,...] [--mesh FILE ...] [--mesh-scale S]
//                [--no-library] [--bin-size X,Y] [--wall-height H] [--camera-height H] ...
//   fitgrasp-sim --list-objects [--json]
//
// Writes scene.json, cloud.pcd, depth_0.png, depth_1.png, preview.png, bin.stl and meshes/.
// Progress goes to stderr; bad input exits with status 2 and a message naming the value.
#include <cstdio>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/sim/object_library.h"
#include "core/sim/scene_generator.h"
#include "core/sim/scene_writer.h"

namespace fitgrasp {
namespace {

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "fitgrasp-sim: error: %s\n", std::string(status.message()).c_str());
  return status.code() == absl::StatusCode::kInvalidArgument ||
                 status.code() == absl::StatusCode::kNotFound
             ? 2
             : 1;
}

// Parses "a,b[,c]" into exactly `n` numbers.
absl::StatusOr<std::vector<double>> ParseNumbers(const std::string& text, size_t n,
                                                 const std::string& option) {
  std::vector<double> values;
  for (absl::string_view part : absl::StrSplit(text, ',')) {
    double v = 0.0;
    if (!absl::SimpleAtod(part, &v)) {
      return absl::InvalidArgumentError(
          absl::StrCat(option, " '", text, "': '", part, "' is not a number"));
    }
    values.push_back(v);
  }
  if (values.size() != n) {
    return absl::InvalidArgumentError(
        absl::StrCat(option, " '", text, "': expected ", n, " comma-separated numbers"));
  }
  return values;
}

int ListObjects(bool json) {
  const std::vector<LibraryObjectInfo>& parts = ListLibraryObjects();
  if (json) {
    for (const LibraryObjectInfo& p : parts) {
      const Eigen::Vector3d& q = p.grasp.p_OF;
      const Eigen::Vector3d& a = p.grasp.axis_O;
      std::printf("%s\n", nlohmann::json({{"id", p.id},
                                          {"name", p.name},
                                          {"category", p.category},
                                          {"grasp_feature", p.grasp.description},
                                          {"gripper", p.gripper},
                                          {"grasp_width", p.grasp.width},
                                          {"grasp_point", {q.x(), q.y(), q.z()}},
                                          {"grasp_axis", {a.x(), a.y(), a.z()}}})
                              .dump()
                              .c_str());
    }
    return 0;
  }
  std::printf("%-26s %-14s %-8s %-9s %s\n", "id", "category", "grasp", "gripper",
              "name / grasp feature");
  for (const LibraryObjectInfo& p : parts) {
    std::printf("%-26s %-14s %5.1f mm %-9s %s / %s\n", p.id.c_str(), p.category.c_str(),
                p.grasp.width * 1e3, p.gripper.c_str(), p.name.c_str(),
                p.grasp.description.c_str());
  }
  std::printf("%zu parts in %zu categories\n", parts.size(), ListLibraryCategories().size());
  return 0;
}

int Run(int argc, char** argv) {
  CLI::App app{"fitgrasp-sim: simulated bin-picking scenes (parts, bin, two depth cameras)"};
  SceneOptions options;
  std::string out, clutter = "light", bin_size, camera_target, resolution;
  int objects = 0;
  bool list = false, json = false, quiet = false, no_library = false;
  app.add_option("--out", out, "Scene folder to write (created)");
  app.add_option("--objects", objects, "Number of parts (default: by --clutter)");
  app.add_option("--seed", options.seed, "Seed of every random choice")->capture_default_str();
  app.add_option("--clutter", clutter, "light (3-6 parts) or heavy (20-26 parts)")
      ->capture_default_str();
  app.add_option("--ids", options.library_ids, "Library part ids to draw from")->delimiter(',');
  app.add_option("--categories", options.categories, "Library categories to draw from")
      ->delimiter(',');
  app.add_option("--mesh", options.user_meshes, "User part mesh (STL/OBJ/PLY); repeatable");
  app.add_option("--mesh-scale", options.user_mesh_scale,
                 "Unit scale of --mesh files (0.001 for millimetres)")
      ->capture_default_str();
  app.add_flag("--no-library", no_library, "Draw only from --mesh files");
  app.add_option("--bin-size", bin_size, "Inner floor X,Y in metres (default 0.30,0.20)");
  app.add_option("--wall-height", options.bin.wall_height, "Bin wall height, m")
      ->capture_default_str();
  app.add_option("--wall-thickness", options.bin.wall_thickness, "Bin wall thickness, m")
      ->capture_default_str();
  app.add_option("--camera-height", options.cameras.height_above_floor,
                 "Cameras above the bin floor, m")
      ->capture_default_str();
  app.add_option("--camera-spread", options.cameras.spread,
                 "Each camera's offset from the bin centre line, m")
      ->capture_default_str();
  app.add_option("--camera-target", camera_target,
                 "Point the cameras look at X,Y,Z (bin frame, m)");
  app.add_option("--resolution", resolution, "Camera image size WxH (default 640x480)");
  app.add_option("--focal", options.cameras.focal_px, "Camera focal length, px")
      ->capture_default_str();
  app.add_option("--noise", options.sensor.noise_k, "Depth noise k in sigma = k z^2, 1/m")
      ->capture_default_str();
  app.add_option("--stereo-baseline", options.sensor.stereo_baseline,
                 "Stereo baseline for occlusion shadows, m (0 = off)")
      ->capture_default_str();
  app.add_option("--voxel", options.fusion.voxel, "Voxel thinning of the fused cloud, m")
      ->capture_default_str();
  app.add_flag("--list-objects", list, "List the object library and exit");
  app.add_flag("--json", json, "With --list-objects: one JSON object per line");
  app.add_flag("--quiet", quiet, "No progress on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (list) return ListObjects(json);
  if (out.empty()) return Fail(absl::InvalidArgumentError("--out DIR is required"));
  if (clutter == "light") {
    options.clutter = ClutterLevel::kLight;
  } else if (clutter == "heavy") {
    options.clutter = ClutterLevel::kHeavy;
  } else {
    return Fail(absl::InvalidArgumentError(
        absl::StrCat("--clutter '", clutter, "': expected light or heavy")));
  }
  if (app.count("--objects") > 0) options.num_objects = objects;
  options.use_library = !no_library;
  if (!bin_size.empty()) {
    absl::StatusOr<std::vector<double>> xy = ParseNumbers(bin_size, 2, "--bin-size");
    if (!xy.ok()) return Fail(xy.status());
    options.bin.inner_size = {(*xy)[0], (*xy)[1]};
  }
  if (!camera_target.empty()) {
    absl::StatusOr<std::vector<double>> p = ParseNumbers(camera_target, 3, "--camera-target");
    if (!p.ok()) return Fail(p.status());
    options.cameras.target_B = {(*p)[0], (*p)[1], (*p)[2]};
  }
  if (!resolution.empty()) {
    const std::vector<std::string> wh = absl::StrSplit(resolution, 'x');
    if (wh.size() != 2 || !absl::SimpleAtoi(wh[0], &options.cameras.width) ||
        !absl::SimpleAtoi(wh[1], &options.cameras.height)) {
      return Fail(absl::InvalidArgumentError(
          absl::StrCat("--resolution '", resolution, "': expected WxH, e.g. 640x480")));
    }
    options.cameras.focal_px *= options.cameras.width / 640.0;
  }
  options.generator = "fitgrasp-sim 0.1.0";
  ProgressCallback progress = nullptr;
  if (!quiet) {
    progress = [](const std::string& line) {
      std::fprintf(stderr, "fitgrasp-sim: %s\n", line.c_str());
    };
  }
  absl::StatusOr<GeneratedScene> scene = GenerateScene(options, progress);
  if (!scene.ok()) return Fail(scene.status());
  if (absl::Status written = WriteSceneFolder(*scene, out); !written.ok()) return Fail(written);
  if (!quiet) {
    std::fprintf(stderr, "fitgrasp-sim: wrote %s: %zu objects, %d cloud points (%.2f s)\n",
                 out.c_str(), scene->description.objects.size(), scene->cloud.size(),
                 scene->timings.total_s);
  }
  return 0;
}

}  // namespace
}  // namespace fitgrasp

int main(int argc, char** argv) { return fitgrasp::Run(argc, argv); }
