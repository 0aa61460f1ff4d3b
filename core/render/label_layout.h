#pragma once

#include <vector>

#include <Eigen/Core>

namespace fitgrasp {

/// An axis-aligned text box in image pixels: top-left corner and size.
struct LabelBox {
  Eigen::Vector2d top_left = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

/// Whether two boxes share any pixel area (touching edges do not count).
bool Overlaps(const LabelBox& a, const LabelBox& b);

/// Places one label beside each anchor point (pixels), in order (earlier labels, the better
/// grasps, keep the best places), so that no two labels overlap and each stays inside a
/// `width` × `height` image where it fits. A label goes up and to the right of its anchor by
/// `offset` pixels when that place is free; otherwise it moves down (then up) in steps of its
/// own height, then to the anchor's left, to the nearest free place. `sizes[i]` is label i's
/// width and height. Grasps of one part crowd a few pixels (members of one family lie millimetres
/// apart), and their rank numbers were printed over one another.
std::vector<LabelBox> PlaceLabels(const std::vector<Eigen::Vector2d>& anchors,
                                  const std::vector<Eigen::Vector2d>& sizes, int width, int height,
                                  double offset = 6.0);

}  // namespace fitgrasp
