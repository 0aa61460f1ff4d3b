#include "core/sim/scene_writer.h"

#include <filesystem>

#include "absl/strings/str_cat.h"

#include "core/common/status_macros.h"
#include "core/geometry/cloud_io.h"
#include "core/geometry/mesh_io.h"
#include "core/sim/depth_png.h"
#include "core/sim/depth_preview.h"

namespace fitgrasp {

absl::Status WriteSceneFolder(const GeneratedScene& scene, const std::string& dir) {
  namespace fs = std::filesystem;
  const SceneDescription& d = scene.description;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "meshes", ec);
  if (ec) {
    return absl::InternalError(
        absl::StrCat("cannot create scene folder '", dir, "': ", ec.message()));
  }
  const fs::path root(dir);
  for (const SimObjectModel& model : scene.models) {
    FITGRASP_RETURN_IF_ERROR(
        SaveMeshStl((root / "meshes" / (model.name + ".stl")).string(), model.mesh));
  }
  FITGRASP_RETURN_IF_ERROR(SaveMeshStl((root / d.bin.mesh).string(), scene.bin_mesh));
  std::vector<std::string> titles;
  for (size_t i = 0; i < d.cameras.size(); ++i) {
    const CameraDescription& c = d.cameras[i];
    FITGRASP_RETURN_IF_ERROR(
        SaveDepthPng((root / c.depth_png).string(), scene.depth[i], c.depth_scale));
    titles.push_back(absl::StrCat(c.name, "  (", scene.depth[i].valid_count(), " returns)"));
  }
  FITGRASP_RETURN_IF_ERROR(SaveDepthPreview((root / "preview.png").string(), scene.depth, titles));
  FITGRASP_RETURN_IF_ERROR(SavePointCloudPcd((root / d.cloud).string(), scene.cloud));
  return SaveSceneDescription(d, (root / "scene.json").string());
}

}  // namespace fitgrasp
