#include "core/render/label_layout.h"

#include <gtest/gtest.h>

namespace fitgrasp {
namespace {

TEST(LabelLayoutTest, BoxesOverlapOnlyWhenTheyShareArea) {
  EXPECT_TRUE(Overlaps({{0, 0}, {10, 10}}, {{5, 5}, {10, 10}}));
  EXPECT_FALSE(Overlaps({{0, 0}, {10, 10}}, {{10, 0}, {10, 10}}));  // Side by side.
  EXPECT_FALSE(Overlaps({{0, 0}, {10, 10}}, {{0, 12}, {10, 10}}));
}

TEST(LabelLayoutTest, ALoneLabelSitsUpAndRightOfItsAnchor) {
  const auto boxes = PlaceLabels({{100, 100}}, {{20, 12}}, 960, 720);

  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes[0].top_left.x(), 106.0);
  EXPECT_DOUBLE_EQ(boxes[0].top_left.y(), 82.0);  // 100 - 6 - 12.
}

TEST(LabelLayoutTest, LabelsOfCrowdedGraspsDoNotOverlap) {
  // Ten grasps of one part within 3 px of one another, as in the demo's picture.
  std::vector<Eigen::Vector2d> anchors, sizes;
  for (int i = 0; i < 10; ++i) {
    anchors.emplace_back(400 + 0.3 * i, 300 + 0.2 * i);
    sizes.emplace_back(i == 0 ? 12 : 14, 14);
  }

  const auto boxes = PlaceLabels(anchors, sizes, 960, 720);

  ASSERT_EQ(boxes.size(), anchors.size());
  EXPECT_DOUBLE_EQ(boxes[0].top_left.x(), 406.0);  // The best grasp keeps its place.
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      EXPECT_FALSE(Overlaps(boxes[i], boxes[j])) << i << " and " << j;
    }
    // Near its grasp: within a few label heights.
    EXPECT_LT((boxes[i].top_left - anchors[i]).norm(), 100.0) << i;
  }
}

TEST(LabelLayoutTest, LabelsStayInsideTheImage) {
  const auto boxes = PlaceLabels({{955, 2}, {1, 715}}, {{30, 14}, {30, 14}}, 960, 720);

  for (const LabelBox& b : boxes) {
    EXPECT_GE(b.top_left.x(), 0.0);
    EXPECT_GE(b.top_left.y(), 0.0);
    EXPECT_LE(b.top_left.x() + b.size.x(), 960.0);
    EXPECT_LE(b.top_left.y() + b.size.y(), 720.0);
  }
}

}  // namespace
}  // namespace fitgrasp
