#pragma once

#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include <Eigen/Core>

#include "core/geometry/point_cloud.h"
#include "core/gripper/gripper_model.h"
#include "core/planning/grasp_candidate.h"

namespace fitgrasp {

/// A pinhole view of the cloud frame C (looking along +z_C), pixels.
struct PinholeView {
  int width = 960;
  int height = 720;
  double fx = 800.0, fy = 800.0, cx = 479.5, cy = 359.5;
};

/// A view that fits every point of `cloud` (3-D, frame C, in front of the origin) into an image
/// at most `max_width` × `max_height` pixels, looking along +z_C from the frame origin.
PinholeView FitView(const PointCloud& cloud, int max_width = 960, int max_height = 720);

/// Options of RenderGrasps.
struct GraspRenderOptions {
  int point_radius_px = 1;  ///< Splat radius of each cloud point.
  int max_grasps = 20;      ///< Draw at most this many (best first).
  bool labels = true;       ///< Rank number beside each grasp.
  bool name_tools = true;   ///< With several grippers, the gripper's name after the rank.
  std::string title;        ///< Text in the top-left corner (e.g. the summary line).
};

/// Renders the cloud's depth seen from `view` in a jet colormap (red near, blue far) and draws
/// the grasps over it: each gripper part (fingers at the grasp width, palm, wrist) as the outline
/// of its projected vertices, the best grasp green, later ones shading to yellow, with its rank.
/// Writes a PNG. Errors: kInvalidArgument for an empty cloud, kInternal when the file cannot be
/// written.
absl::Status RenderGrasps(const PointCloud& cloud, const GripperModel& gripper,
                          const std::vector<GraspCandidate>& grasps, const PinholeView& view,
                          const std::string& png_path, const GraspRenderOptions& options = {});

/// The same for the grasps of a tool set (PlanWithToolSet): each grasp drawn with
/// `grippers[grasp.tool]`, labelled with its rank and that gripper's name. kInvalidArgument also
/// when a grasp's tool has no gripper here.
absl::Status RenderGrasps(const PointCloud& cloud, const std::vector<const GripperModel*>& grippers,
                          const std::vector<GraspCandidate>& grasps, const PinholeView& view,
                          const std::string& png_path, const GraspRenderOptions& options = {});

}  // namespace fitgrasp
