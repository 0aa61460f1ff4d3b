#include "core/sim/object_placer.h"

#include <gtest/gtest.h>

#include "core/common/status_macros.h"
#include "core/sim/bin_model.h"
#include "core/sim/object_library.h"
#include "tests/core/sim/fcl_oracle.h"

namespace fitgrasp {
namespace {

constexpr double kRestTolerance = 1.5e-3;  // A settled part is this close to its support.

std::vector<SimObjectModel> Models(const std::vector<std::string>& ids) {
  std::vector<SimObjectModel> models;
  for (const std::string& id : ids) {
    absl::StatusOr<SimObjectModel> m = LibraryObjectModel(id);
    FITGRASP_DEMAND(m.ok());
    models.push_back(*m);
  }
  return models;
}

// The bin (index 0) and every placed part, for the FCL oracle.
std::vector<testing::PlacedMesh> Bodies(const BinDescription& bin, const TriangleMesh& bin_mesh,
                                        const std::vector<SimObjectModel>& models,
                                        const std::vector<int>& order,
                                        const PlacementResult& placed) {
  std::vector<testing::PlacedMesh> bodies = {{&bin_mesh, bin.X_WB}};
  for (size_t k = 0; k < order.size(); ++k) {
    bodies.push_back({&models[order[k]].mesh, placed.X_WO[k]});
  }
  return bodies;
}

BinDescription Bin(double x, double y, double wall_height = 0.12) {
  BinDescription bin;
  bin.inner_size = {x, y};
  bin.wall_height = wall_height;
  return bin;
}

const std::vector<std::string> kMix = {
    "shaft_d20_l80",    "hex_nut_m16", "l_profile_40x30x5_w24", "o_ring_28x6",
    "spur_gear_z12_m2", "j_hook_w12",  "flat_washer_m16",       "u_channel_40x25x4_w22"};

TEST(ObjectPlacerTest, NoInterpenetrationOverManySeeds) {
  const BinDescription bin = Bin(0.16, 0.12);
  const TriangleMesh bin_mesh = MakeBinMesh(bin);
  const std::vector<SimObjectModel> models = Models(kMix);
  const std::vector<int> order = {0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 4, 7};

  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const absl::StatusOr<PlacementResult> placed =
        DropAndSettle(bin, models, order, {.seed = seed});
    ASSERT_TRUE(placed.ok()) << placed.status();

    const std::vector<std::string> hits =
        testing::FindInterpenetrations(Bodies(bin, bin_mesh, models, order, *placed));
    EXPECT_TRUE(hits.empty()) << "seed " << seed << ": " << hits.front();
  }
}

TEST(ObjectPlacerTest, EveryPartRestsOnSomethingInsideTheWalls) {
  const BinDescription bin = Bin(0.16, 0.12);
  const TriangleMesh bin_mesh = MakeBinMesh(bin);
  const std::vector<SimObjectModel> models = Models(kMix);
  const std::vector<int> order = {0, 1, 2, 3, 4, 5, 6, 7};

  const absl::StatusOr<PlacementResult> placed = DropAndSettle(bin, models, order, {.seed = 5});

  ASSERT_TRUE(placed.ok()) << placed.status();
  const std::vector<testing::PlacedMesh> bodies = Bodies(bin, bin_mesh, models, order, *placed);
  for (size_t k = 0; k < order.size(); ++k) {
    const Eigen::Matrix3Xd p_W = placed->X_WO[k] * models[order[k]].mesh.vertices;
    EXPECT_LT(testing::DistanceToOthers(bodies, static_cast<int>(k) + 1), kRestTolerance) << k;
    EXPECT_GE(p_W.row(2).minCoeff(), 0.0) << k;
    EXPECT_LE(p_W.row(0).cwiseAbs().maxCoeff(), 0.5 * bin.inner_size.x()) << k;
    EXPECT_LE(p_W.row(1).cwiseAbs().maxCoeff(), 0.5 * bin.inner_size.y()) << k;
  }
}

TEST(ObjectPlacerTest, ALongShaftComesToLieFlat) {
  const std::vector<SimObjectModel> models = Models({"shaft_d16_l110"});

  const absl::StatusOr<PlacementResult> placed = DropAndSettle({}, models, {0}, {.seed = 3});

  ASSERT_TRUE(placed.ok()) << placed.status();
  const Eigen::Vector3d axis_W = placed->X_WO[0].linear().col(2);
  EXPECT_LT(std::abs(axis_W.z()), 0.05);                        // Axis horizontal.
  EXPECT_NEAR(placed->X_WO[0].translation().z(), 0.008, 3e-4);  // Resting on its radius.
}

TEST(ObjectPlacerTest, SameSeedGivesTheSamePoses) {
  const std::vector<SimObjectModel> models = Models(kMix);
  const std::vector<int> order = {3, 1, 4, 1, 5};

  const absl::StatusOr<PlacementResult> a = DropAndSettle({}, models, order, {.seed = 9});
  const absl::StatusOr<PlacementResult> b = DropAndSettle({}, models, order, {.seed = 9});

  ASSERT_TRUE(a.ok() && b.ok());
  for (size_t k = 0; k < order.size(); ++k) {
    EXPECT_TRUE(a->X_WO[k].matrix() == b->X_WO[k].matrix()) << k;
  }
}

TEST(ObjectPlacerTest, PartLargerThanTheBinIsInvalidArgumentNamingIt) {
  const std::vector<SimObjectModel> models = Models({"shaft_d16_l110"});
  const BinDescription small = Bin(0.06, 0.05);

  const absl::StatusOr<PlacementResult> placed = DropAndSettle(small, models, {0});

  ASSERT_FALSE(placed.ok());
  EXPECT_EQ(placed.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(placed.status().message().find("shaft_d16_l110"), std::string::npos);
  EXPECT_NE(placed.status().message().find("does not fit"), std::string::npos);
}

TEST(ObjectPlacerTest, OverfullBinIsInvalidArgument) {
  const std::vector<SimObjectModel> models = Models({"hex_nut_m16"});
  const BinDescription tiny = Bin(0.05, 0.05, 0.02);

  const absl::StatusOr<PlacementResult> placed =
      DropAndSettle(tiny, models, std::vector<int>(12, 0), {.max_attempts = 3});

  ASSERT_FALSE(placed.ok());
  EXPECT_EQ(placed.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(placed.status().message().find("bin too small"), std::string::npos);
}

TEST(ObjectPlacerTest, RejectsBadOptionsAndDropOrder) {
  const std::vector<SimObjectModel> models = Models({"hex_nut_m16"});

  const absl::Status gap = Validate(PlacementOptions{.contact_gap = 0.0});
  const absl::StatusOr<PlacementResult> order = DropAndSettle({}, models, {1});

  EXPECT_NE(gap.message().find("contact_gap"), std::string::npos);
  EXPECT_EQ(order.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(order.status().message().find("drop_order[0] = 1"), std::string::npos);
}

}  // namespace
}  // namespace fitgrasp
