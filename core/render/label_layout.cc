#include "core/render/label_layout.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace fitgrasp {
namespace {

// `box` moved inside the image where it fits (a box larger than the image keeps its corner).
LabelBox Clamp(LabelBox box, int width, int height) {
  box.top_left.x() = std::clamp(box.top_left.x(), 0.0, std::max(0.0, width - box.size.x()));
  box.top_left.y() = std::clamp(box.top_left.y(), 0.0, std::max(0.0, height - box.size.y()));
  return box;
}

}  // namespace

bool Overlaps(const LabelBox& a, const LabelBox& b) {
  return a.top_left.x() < b.top_left.x() + b.size.x() &&
         b.top_left.x() < a.top_left.x() + a.size.x() &&
         a.top_left.y() < b.top_left.y() + b.size.y() &&
         b.top_left.y() < a.top_left.y() + a.size.y();
}

std::vector<LabelBox> PlaceLabels(const std::vector<Eigen::Vector2d>& anchors,
                                  const std::vector<Eigen::Vector2d>& sizes, int width, int height,
                                  double offset) {
  std::vector<LabelBox> placed;
  placed.reserve(anchors.size());
  constexpr int kSteps = 40;  // Tried places per side, each a label's height further away.
  for (size_t i = 0; i < anchors.size(); ++i) {
    const Eigen::Vector2d size = i < sizes.size() ? sizes[i] : Eigen::Vector2d::Zero();
    const Eigen::Vector2d& a = anchors[i];
    // Up and to the right (text above its baseline, as cv::putText draws it), else the left.
    const double right = a.x() + offset, left = a.x() - offset - size.x();
    const double top = a.y() - offset - size.y();
    auto free = [&](const LabelBox& box) {
      return std::none_of(placed.begin(), placed.end(),
                          [&](const LabelBox& p) { return Overlaps(p, box); });
    };
    LabelBox best = Clamp({{right, top}, size}, width, height);
    bool found = free(best);
    for (int k = 1; k <= kSteps && !found; ++k) {
      for (const double x : {right, left}) {
        for (const double dy : {k * size.y(), -k * size.y()}) {
          const LabelBox box = Clamp({{x, top + dy}, size}, width, height);
          if (free(box)) {
            best = box;
            found = true;
            break;
          }
        }
        if (found) break;
      }
    }
    placed.push_back(best);
  }
  return placed;
}

}  // namespace fitgrasp
