#include "core/sim/scene_generator.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <random>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

#include "core/common/status_macros.h"
#include "core/geometry/mesh_primitives.h"
#include "core/sim/bin_model.h"
#include "core/sim/depth_renderer.h"
#include "core/sim/object_library.h"

namespace fitgrasp {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// SplitMix64: independent sub-seeds from one scene seed.
uint64_t SubSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Library ids selected by `ids` and `categories` (all when both are empty).
absl::StatusOr<std::vector<std::string>> SelectLibraryIds(const SceneOptions& options) {
  std::vector<std::string> selected;
  if (!options.use_library) return selected;
  const std::vector<LibraryObjectInfo>& library = ListLibraryObjects();
  std::set<std::string> known_ids, known_categories;
  for (const LibraryObjectInfo& info : library) {
    known_ids.insert(info.id);
    known_categories.insert(info.category);
  }
  for (const std::string& id : options.library_ids) {
    if (!known_ids.count(id)) {
      return absl::InvalidArgumentError(absl::StrCat("unknown library object '", id,
                                                     "' (fitgrasp-sim --list-objects lists them)"));
    }
  }
  for (const std::string& c : options.categories) {
    if (!known_categories.count(c)) {
      return absl::InvalidArgumentError(absl::StrCat("unknown object category '", c, "'; known: ",
                                                     absl::StrJoin(ListLibraryCategories(), ", ")));
    }
  }
  const bool all = options.library_ids.empty() && options.categories.empty();
  for (const LibraryObjectInfo& info : library) {
    const bool by_id = std::find(options.library_ids.begin(), options.library_ids.end(), info.id) !=
                       options.library_ids.end();
    const bool by_category = std::find(options.categories.begin(), options.categories.end(),
                                       info.category) != options.categories.end();
    if (all || by_id || by_category) selected.push_back(info.id);
  }
  return selected;
}

// The pool of distinct parts, each with a unique mesh file name.
absl::StatusOr<std::vector<SimObjectModel>> LoadPool(const SceneOptions& options) {
  FITGRASP_ASSIGN_OR_RETURN(const std::vector<std::string> ids, SelectLibraryIds(options));
  std::vector<SimObjectModel> pool;
  for (const std::string& id : ids) {
    FITGRASP_ASSIGN_OR_RETURN(SimObjectModel model, LibraryObjectModel(id));
    pool.push_back(std::move(model));
  }
  std::set<std::string> names;
  for (const SimObjectModel& m : pool) names.insert(m.name);
  for (const std::string& path : options.user_meshes) {
    FITGRASP_ASSIGN_OR_RETURN(SimObjectModel model,
                              LoadUserObjectModel(path, options.user_mesh_scale));
    const std::string stem = model.name;
    for (int k = 2; names.count(model.name); ++k) model.name = absl::StrCat(stem, "_", k);
    names.insert(model.name);
    pool.push_back(std::move(model));
  }
  if (pool.empty()) {
    return absl::InvalidArgumentError(
        "no part to drop: the library selection is empty and no user mesh was given");
  }
  return pool;
}

// Which pool entry each dropped part is: shuffled passes through the pool, so every part shows
// up before any repeats.
std::vector<int> DrawParts(int pool_size, int count, std::mt19937_64* rng) {
  std::vector<int> draw;
  std::vector<int> pass(pool_size);
  while (static_cast<int>(draw.size()) < count) {
    for (int i = 0; i < pool_size; ++i) pass[i] = i;
    std::shuffle(pass.begin(), pass.end(), *rng);
    for (int i = 0; i < pool_size && static_cast<int>(draw.size()) < count; ++i) {
      draw.push_back(pass[i]);
    }
  }
  return draw;
}

}  // namespace

absl::Status Validate(const SceneOptions& o) {
  if (o.num_objects && (*o.num_objects < 1 || *o.num_objects > 200)) {
    return absl::InvalidArgumentError(
        absl::StrCat("number of objects = ", *o.num_objects, "; a scene needs 1 .. 200 objects"));
  }
  if (!o.use_library && o.user_meshes.empty()) {
    return absl::InvalidArgumentError("the library is off and no user mesh was given");
  }
  if (!(o.user_mesh_scale > 0.0 && o.user_mesh_scale <= 1000.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("user mesh unit scale = ", o.user_mesh_scale, "; expected (0, 1000]"));
  }
  FITGRASP_RETURN_IF_ERROR(ValidateBin(o.bin));
  FITGRASP_RETURN_IF_ERROR(Validate(o.cameras));
  FITGRASP_RETURN_IF_ERROR(Validate(o.sensor));
  FITGRASP_RETURN_IF_ERROR(Validate(o.placement));
  FITGRASP_RETURN_IF_ERROR(Validate(o.fusion));
  return absl::OkStatus();
}

absl::StatusOr<GeneratedScene> GenerateScene(const SceneOptions& options,
                                             const ProgressCallback& progress) {
  const Clock::time_point start = Clock::now();
  auto report = [&progress](const std::string& line) {
    if (progress) progress(line);
  };
  FITGRASP_RETURN_IF_ERROR(Validate(options));
  GeneratedScene scene;
  SceneDescription& d = scene.description;
  d.seed = options.seed;
  d.generator = options.generator;
  d.bin = options.bin;
  d.bin.mesh = "bin.stl";
  FITGRASP_ASSIGN_OR_RETURN(d.cameras, MakeCameraRig(d.bin, options.cameras));
  d.cloud = "cloud.pcd";
  d.cloud_frame = d.cameras.front().name;

  Clock::time_point t = Clock::now();
  FITGRASP_ASSIGN_OR_RETURN(std::vector<SimObjectModel> pool, LoadPool(options));
  std::mt19937_64 rng(SubSeed(options.seed, 0));
  int count = 0;
  if (options.num_objects) {
    count = *options.num_objects;
  } else if (options.clutter == ClutterLevel::kLight) {
    count = std::uniform_int_distribution<int>(3, 6)(rng);
  } else {
    count = std::uniform_int_distribution<int>(20, 26)(rng);
  }
  const std::vector<int> draw = DrawParts(static_cast<int>(pool.size()), count, &rng);
  scene.timings.load_s = Seconds(t);
  report(absl::StrFormat("%d parts drawn from a pool of %d (%.2f s)", count, pool.size(),
                         scene.timings.load_s));

  t = Clock::now();
  PlacementOptions placement = options.placement;
  placement.seed = SubSeed(options.seed, 1);
  FITGRASP_ASSIGN_OR_RETURN(PlacementResult placed, DropAndSettle(d.bin, pool, draw, placement));
  scene.timings.place_s = Seconds(t);
  scene.distance_queries = placed.distance_queries;
  report(absl::StrFormat("dropped and settled %d parts (%.2f s, %d FCL distance queries)", count,
                         scene.timings.place_s, placed.distance_queries));

  // Keep only the models used, in order of first use.
  std::map<int, int> used;
  for (int p : draw) {
    if (used.emplace(p, static_cast<int>(scene.models.size())).second) {
      scene.models.push_back(pool[p]);
    }
  }
  for (int k = 0; k < count; ++k) {
    const SimObjectModel& m = pool[draw[k]];
    SceneObject o;
    o.id = k;
    o.name = m.name;
    o.category = m.category;
    o.library_id = m.library_id;
    o.mesh = absl::StrCat("meshes/", m.name, ".stl");
    o.X_WO = placed.X_WO[k];
    d.objects.push_back(o);
    scene.object_model.push_back(used.at(draw[k]));
  }

  t = Clock::now();
  scene.bin_mesh = MakeBinMesh(d.bin);
  std::vector<RenderItem> items = {{&scene.bin_mesh, d.bin.X_WB, -1}};
  const TriangleMesh floor = MakeBoxMesh({4.0, 4.0, 0.02});
  if (options.render_floor) {
    items.push_back(
        {&floor, d.bin.X_WB * Eigen::Translation3d(0.0, 0.0, -d.bin.floor_thickness - 0.01), -1});
  }
  for (size_t k = 0; k < d.objects.size(); ++k) {
    items.push_back({&scene.models[scene.object_model[k]].mesh, d.objects[k].X_WO,
                     static_cast<int32_t>(d.objects[k].id)});
  }
  for (size_t i = 0; i < d.cameras.size(); ++i) {
    DepthSensorOptions sensor = options.sensor;
    sensor.seed = SubSeed(options.seed, 10 + i);
    FITGRASP_ASSIGN_OR_RETURN(DepthImage image, SimulateDepthSensor(d.cameras[i], items, sensor));
    scene.depth.push_back(std::move(image));
  }
  scene.timings.render_s = Seconds(t);
  report(absl::StrFormat("rendered %d cameras, %d + %d returns (%.2f s)", d.cameras.size(),
                         scene.depth[0].valid_count(), scene.depth.back().valid_count(),
                         scene.timings.render_s));

  t = Clock::now();
  CloudFusionOptions fusion = options.fusion;
  if (options.crop_cloud_to_bin) {
    const Eigen::Matrix3Xd bin_W = d.bin.X_WB * scene.bin_mesh.vertices;
    AlignedBox crop = BoundingBox(bin_W);
    crop.min.z() += 1e-3;  // Above the floor the bin stands on.
    crop.max.z() += 0.5;
    fusion.crop_W = crop;
  }
  FITGRASP_ASSIGN_OR_RETURN(scene.cloud, FuseCameraClouds(scene.depth, d.cameras, 0, fusion));
  d.cloud_points = scene.cloud.size();
  scene.timings.fusion_s = Seconds(t);
  scene.timings.total_s = Seconds(start);
  report(absl::StrFormat("fused cloud: %d points with normals and labels in %s (%.2f s)",
                         scene.cloud.size(), d.cloud_frame, scene.timings.fusion_s));
  return scene;
}

}  // namespace fitgrasp
