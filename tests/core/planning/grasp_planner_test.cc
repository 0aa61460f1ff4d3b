#include "core/planning/grasp_planner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/gripper/gripper_yaml.h"
#include "core/planning/planner_overrides.h"
#include "tests/testing/collision_volume.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::DefaultGripper;
using testing::DefaultVolume;

PlanRequest ShaftRequest(uint64_t seed = 7) {
  PlanRequest request;
  request.cloud = testing::ShaftOnTable();
  request.seed = seed;
  request.options.max_grasps = 5;
  request.options.max_isf_runs = 120;
  request.options.time_budget_s = 30.0;
  return request;
}

TEST(GraspPlannerTest, FindsCollisionFreeGraspsOnAShaftLyingOnATable) {
  const GraspPlanner planner;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), ShaftRequest());

  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_GE(result->grasps.size(), 1u) << result->no_grasp_reason;
  for (const GraspCandidate& g : result->grasps) {
    EXPECT_TRUE(g.collision_free);
    EXPECT_NEAR(g.width, 0.020, 0.001);
    EXPECT_NEAR(g.X_CG.translation().z(), 0.49, 0.002);     // On the shaft's axis.
    EXPECT_GT(std::abs(g.X_CG.linear().col(0).x()), 0.99);  // Grooves along the shaft.
    EXPECT_EQ(g.virtual_support, 0.0);  // No side completion: every pair is a measured point.
  }
}

TEST(GraspPlannerTest, WithABinModelGraspsApproachAlongTheBinsDownAxis) {
  // The same shaft seen by a camera tilted 25° about x: the bin's "down" is not the camera's +z.
  const Eigen::Isometry3d X_CW = testing::Pose({0.0, 0.03, 0.02}, {0.4363323129985824, 0, 0});
  PlanRequest request = ShaftRequest();
  request.cloud.points = X_CW * request.cloud.points;  // Columns: X_CW applied per point.
  request.cloud.normals = X_CW.linear() * request.cloud.normals;
  request.cloud.sensor_origin = X_CW * Eigen::Vector3d::Zero();
  BinModel bin;
  bin.inner_size = {0.25, 0.25};
  // Bin frame: floor at the table (z = 0.5 in the untilted camera frame), +z_B toward the camera.
  bin.X_CB = X_CW * testing::Pose({0.0, 0.0, 0.5}, {M_PI, 0, 0});
  request.bin = bin;
  const Eigen::Vector3d down_C = -bin.X_CB.linear().col(2);
  const GraspPlanner planner;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_GE(result->grasps.size(), 1u) << result->no_grasp_reason;
  for (const GraspCandidate& g : result->grasps) {
    // Members of a free-rotation family lean away from it by their tilt.
    EXPECT_NEAR(std::acos(std::min(1.0, g.approach_C.dot(down_C))), std::abs(g.family_tilt), 0.15)
        << "approach " << g.approach_C.transpose() << ", tilt " << g.family_tilt;
  }
}

TEST(GraspPlannerTest, GraspsKeepTheirWallClearanceToTheBinModel) {
  // The shaft in a bin 76 mm across it: the 70 mm palm (across the jaw, so across the shaft)
  // has 3 mm to either wall when centred over the shaft.
  PlanRequest request = ShaftRequest();
  BinModel bin = testing::BinOnTable();
  bin.inner_size = {0.25, 0.076};
  request.bin = bin;
  const GraspPlanner planner;

  const auto close = planner.Plan(DefaultGripper(), DefaultVolume(), request);
  request.options.scene.bin_collision.wall_clearance = 0.005;
  const auto kept_off = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(close.ok() && kept_off.ok());
  EXPECT_GE(close->grasps.size(), 1u) << close->no_grasp_reason;
  EXPECT_TRUE(kept_off->grasps.empty());
  EXPECT_THAT(kept_off->no_grasp_reason, ::testing::HasSubstr("every fit hits the bin"));
  int bin_hits = 0;
  for (const auto& [reason, count] : kept_off->rejections) {
    if (reason.rfind("bin_collision:", 0) == 0) bin_hits += count;
  }
  EXPECT_GT(bin_hits, 0);
}

TEST(GraspPlannerTest, AShaftInAGrooveAlsoGivesTiltedMembersOfItsFreeRotation) {
  PlanRequest request = ShaftRequest();
  request.options.max_grasps = 10;
  request.options.free_translation_slide_step = 0.0;  // Tilts only.
  const GraspPlanner planner;

  const auto with = planner.Plan(DefaultGripper(), DefaultVolume(), request);
  request.options.free_rotation_tilt_step = 0.0;
  const auto without = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(with.ok() && without.ok());
  int tilted = 0;
  for (const GraspCandidate& g : with->grasps) {
    if (g.family_tilt == 0.0) continue;
    ++tilted;
    EXPECT_NEAR(std::acos(std::min(1.0, g.approach_C.z())), std::abs(g.family_tilt), 0.1);
    EXPECT_GT(std::abs(g.X_CG.linear().col(0).x()), 0.99);  // Still along the shaft.
    EXPECT_TRUE(g.collision_free);
  }
  EXPECT_GT(tilted, 0);
  EXPECT_EQ(tilted, with->tilted_grasps);
  EXPECT_EQ(without->tilted_grasps, 0);
  for (const GraspCandidate& g : without->grasps) EXPECT_EQ(g.family_tilt, 0.0);
}

TEST(GraspPlannerTest, AShaftInAGrooveAlsoGivesMembersSlidAlongIt) {
  PlanRequest request = ShaftRequest();
  request.options.max_grasps = 10;
  request.options.free_rotation_tilt_step = 0.0;  // Slides only.
  ASSERT_GT(request.options.free_translation_slide_step, request.options.dedup_distance);
  const GraspPlanner planner;

  const auto with = planner.Plan(DefaultGripper(), DefaultVolume(), request);
  request.options.free_translation_slide_step = 0.0;
  const auto without = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(with.ok() && without.ok());
  int slid = 0;
  for (const GraspCandidate& g : with->grasps) {
    EXPECT_TRUE(g.collision_free);
    EXPECT_NEAR(g.X_CG.translation().z(), 0.49, 0.002);     // On the shaft's axis ...
    EXPECT_GT(std::abs(g.X_CG.linear().col(0).x()), 0.99);  // ... grooves along it.
    if (g.family_slide == 0.0) continue;
    ++slid;
    EXPECT_GT(g.family_slide, request.options.dedup_distance);
  }
  EXPECT_GT(slid, 0);
  EXPECT_EQ(slid, with->tilted_grasps);  // Family members, counted as such.
  EXPECT_EQ(with->grasps.size(), 10u);
  // The slid members stand in for ISF runs that would have found the same places.
  EXPECT_LT(with->isf_runs, without->isf_runs);
  for (const GraspCandidate& g : without->grasps) EXPECT_EQ(g.family_slide, 0.0);
}

// A ring (bore 16 mm, outer 26 mm, 10 mm tall) lying on the table on the optical axis, seen
// from the camera at the origin: its top face, its bore wall and the table (also inside the
// bore); its outer wall faces away.
PointCloud RingOnTable() {
  const double table_z = 0.5, top_z = 0.49, bore = 0.008, outer = 0.013, step = 0.001;
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -0.06; x <= 0.06; x += step) {
    for (double y = -0.06; y <= 0.06; y += step) {
      const double r = std::hypot(x, y);
      if (r < bore || r > outer) {
        p.emplace_back(x, y, table_z);
      } else {
        p.emplace_back(x, y, top_z);
      }
      n.emplace_back(0.0, 0.0, -1.0);
    }
  }
  for (int i = 0; i < 100; ++i) {
    const double a = 2.0 * M_PI * i / 100.0;
    for (double z = top_z + step; z < table_z; z += step) {
      p.emplace_back(bore * std::cos(a), bore * std::sin(a), z);
      n.emplace_back(-std::cos(a), -std::sin(a), 0.0);
    }
  }
  PointCloud cloud = testing::CloudFrom(p, n);
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  return cloud;
}

// A request to plan `cloud` with a shipped gripper's YAML planner defaults, a small ISF budget and
// time enough for a loaded machine.
PlanRequest ShippedRequest(const GripperModel& gripper, PointCloud cloud, uint64_t seed,
                           int max_grasps, int max_isf_runs) {
  PlanRequest request;
  request.cloud = std::move(cloud);
  request.seed = seed;
  request.options.max_grasps = max_grasps;
  request.options.max_isf_runs = max_isf_runs;
  request.options.time_budget_s = 30.0;
  EXPECT_THAT(ApplyGripperPlannerDefaults(gripper.spec(), &request.options), testing::IsOk());
  return request;
}

// Plans `cloud` with the shipped gripper grippers/`name` and its YAML planner defaults.
absl::StatusOr<PlanResult> PlanWithShipped(const std::string& name, PointCloud cloud, uint64_t seed,
                                           int max_grasps, int max_isf_runs) {
  const GripperModel gripper = *LoadGripper(testing::SourcePath("grippers/" + name));
  const GripperCollisionVolume volume = *GripperCollisionVolume::Create(gripper);
  const PlanRequest request =
      ShippedRequest(gripper, std::move(cloud), seed, max_grasps, max_isf_runs);
  return GraspPlanner().Plan(gripper, volume, request);
}

TEST(GraspPlannerTest, BladesInARingAlsoGiveSpunMembersAboutTheApproach) {
  const GripperModel bore = *LoadGripper(testing::SourcePath("grippers/bore"));
  const GripperCollisionVolume volume = *GripperCollisionVolume::Create(bore);
  PlanRequest request = ShippedRequest(bore, RingOnTable(), 3, 10, 60);
  ASSERT_GT(request.options.free_rotation_spin_step, 0.0);
  const GraspPlanner planner;

  const auto with = planner.Plan(bore, volume, request);
  request.options.free_rotation_spin_step = 0.0;
  const auto without = planner.Plan(bore, volume, request);

  ASSERT_TRUE(with.ok()) << with.status();
  ASSERT_TRUE(without.ok()) << without.status();
  int spun = 0;
  std::vector<Eigen::Vector3d> closing;
  for (const GraspCandidate& g : with->grasps) {
    EXPECT_TRUE(g.collision_free);
    // The blades open onto the 16 mm bore wall: the fits stop short of it (15.1-15.8 mm with
    // four ISF levels, 14.8-15.8 mm with the three grippers/bore uses since 2026-12-18; the jaw
    // opens the rest of the way onto the wall).
    EXPECT_GT(g.width, 0.0145);
    EXPECT_LT(g.width, 0.0165);
    EXPECT_LT(g.X_CG.translation().head<2>().norm(), 0.001);  // On the ring's axis.
    EXPECT_GT(g.approach_C.z(), std::cos(0.09));              // Down the axis.
    closing.push_back(g.X_CG.linear().col(1));
    if (g.family_tilt != 0.0) ++spun;
  }
  EXPECT_GE(spun, 3) << with->grasps.size() << " grasps";
  EXPECT_EQ(spun, with->tilted_grasps);
  EXPECT_GT(with->grasps.size(), without->grasps.size());
  EXPECT_EQ(without->tilted_grasps, 0);
  // Spun, not repeated: every pair of closing directions differs by more than dedup_angle.
  for (size_t i = 0; i < closing.size(); ++i) {
    for (size_t j = i + 1; j < closing.size(); ++j) {
      EXPECT_LT(std::abs(closing[i].dot(closing[j])), std::cos(request.options.dedup_angle))
          << "grasps " << i << " and " << j;
    }
  }
}

// A gear lying on the table (camera at the origin, looking down +z): its top face at z = 0.49 m
// from its 8 mm bore out to 14 mm, the table at 0.5 m around it and through the bore, on a
// 0.8 mm grid not aligned with the bore; no wall points, as cameras above a small bore see it,
// and the face's pixels within 0.8 mm of the rim dropped over a quarter of it (|angle| < 45°
// about +x), as they are next to a depth jump.
PointCloud GearBoreOnTable() {
  return testing::JitteredHeightField(0.04, 0.0008, 0.0003, 5,
                                      [](double x, double y) -> std::optional<double> {
                                        const double r = std::hypot(x, y);
                                        if (r < 0.004 || r > 0.014) return 0.5;
                                        if (r > 0.0048 || std::abs(std::atan2(y, x)) > 0.25 * M_PI)
                                          return 0.49;
                                        return std::nullopt;
                                      });
}

// grippers/small_bore centres its blades on the bore's rim, the edge of the top face the camera
// saw, and spins them about it. Side completion's virtual wall, the only wall in the cloud, is
// where the face's sampling ends: the fits on it alone stand farther off the axis. (Plan seeds
// 1-8: 8-11 grasps at most 0.15-0.19 mm off the axis; on the wall 0.56-1.58 mm.)
TEST(GraspPlannerTest, SmallBoreBladesStandOnTheRimsAxis) {
  const GripperModel gripper = *LoadGripper(testing::SourcePath("grippers/small_bore"));
  const GripperCollisionVolume volume = *GripperCollisionVolume::Create(gripper);
  PlanRequest request = ShippedRequest(gripper, GearBoreOnTable(), 2, 12, 60);
  ASSERT_TRUE(request.options.centre_on_bore_rim);
  const GraspPlanner planner;

  const auto on_rim = planner.Plan(gripper, volume, request);
  request.options.centre_on_bore_rim = false;
  const auto on_wall = planner.Plan(gripper, volume, request);

  ASSERT_TRUE(on_rim.ok()) << on_rim.status();
  ASSERT_TRUE(on_wall.ok()) << on_wall.status();
  auto farthest = [](const PlanResult& r) {
    double off = 0.0;
    for (const GraspCandidate& g : r.grasps) {
      off = std::max(off, g.X_CG.translation().head<2>().norm());
    }
    return off;
  };
  EXPECT_GE(on_rim->grasps.size(), 10u);
  for (const GraspCandidate& g : on_rim->grasps) {
    EXPECT_TRUE(g.collision_free);
    EXPECT_GT(g.width, 0.0074);  // Opened to the rim less 0.2 mm a side, or short of it.
    EXPECT_LT(g.width, 0.0080);
    EXPECT_GT(g.approach_C.z(), std::cos(0.09));
  }
  EXPECT_LT(farthest(*on_rim), 0.0004);
  EXPECT_GT(farthest(*on_wall), farthest(*on_rim));
  std::printf(
      "gear bore: %zu grasps at most %.2f mm off the axis on the rim, %zu at %.2f on the "
      "wall\n",
      on_rim->grasps.size(), 1e3 * farthest(*on_rim), on_wall->grasps.size(),
      1e3 * farthest(*on_wall));
}

// grippers/washer picks a 2 mm fender washer lying flat in a bin, lower than the floor margin
// and in 0.9 mm of depth noise: FindFlatParts tells it from the floor, its 2 mm blades open in the
// bore 0.5 mm above the floor (the floor's noisy points are no obstacle then, the bin model's
// floor is). Without flat parts the washer is floor noise to the planner. (Noise seeds 1-9, plan
// seeds 1-2: 5-10 grasps, 0.08-0.89 mm off the axis, 9.14-10.05 mm wide, none without.)
TEST(GraspPlannerTest, WasherBladesOpenInTheBoreOfAWasherFlatterThanTheFloorMargin) {
  const GripperModel gripper = *LoadGripper(testing::SourcePath("grippers/washer"));
  const GripperCollisionVolume volume = *GripperCollisionVolume::Create(gripper);
  PlanRequest request =
      ShippedRequest(gripper, testing::WasherOnTable(0.002, 0.00525, 0.013, 1), 1, 10, 60);
  request.bin = testing::BinOnTable();
  ASSERT_GT(request.options.scene.flat_parts.min_height, 0.0);
  const GraspPlanner planner;

  const auto with = planner.Plan(gripper, volume, request);
  request.options.scene.flat_parts.min_height = 0.0;
  const auto without = planner.Plan(gripper, volume, request);

  ASSERT_TRUE(with.ok()) << with.status();
  ASSERT_TRUE(without.ok()) << without.status();
  EXPECT_GE(with->grasps.size(), 8u);
  double off = 0.0, narrowest = 1.0, widest = 0.0;
  for (const GraspCandidate& g : with->grasps) {
    EXPECT_TRUE(g.collision_free);
    // The 10.5 mm bore less the 0.2 mm rim clearance a side, or short of it: a stray point in
    // the bore shrinks the rim; never wider.
    EXPECT_GT(g.width, 0.009);
    EXPECT_LT(g.width, 0.0105);
    narrowest = std::min(narrowest, g.width);
    widest = std::max(widest, g.width);
    EXPECT_GT(g.approach_C.z(), std::cos(0.09));
    // The fingertips, 4 mm past the grasp point, stand 0.5 mm above the floor (z = 0.5).
    const double tip_above_floor = 0.5 - (g.X_CG.translation().z() + 0.004 * g.approach_C.z());
    EXPECT_GT(tip_above_floor, 0.0004);
    EXPECT_LT(tip_above_floor, 0.0012);
    off = std::max(off, g.X_CG.translation().head<2>().norm());
  }
  EXPECT_LT(off, 0.0005);
  EXPECT_TRUE(without->grasps.empty());
  std::printf(
      "fender washer: %zu grasps at most %.2f mm off the axis, %.2f-%.2f mm wide; %zu without "
      "flat parts\n",
      with->grasps.size(), 1e3 * off, 1e3 * narrowest, 1e3 * widest, without->grasps.size());
}

// grippers/plate's 5 mm pads hold a 6 mm bar across its width with their tips above the table;
// grippers/flat_pad's 14 mm pads, lifted clear of the table, keep too little of their face on it.
// (Plan seeds 1-8 gave 3-6 grasps with the plate pads, 2-4 with flat_pad's; seed 4: 6 and 2.
// On seed 1 one plate grasp of six came out 22.4 mm wide, on the noisy completed sides.)
TEST(GraspPlannerTest, LowPadsHoldAFlatBarThatTallPadsCannot) {
  std::map<std::string, int> found;
  for (const std::string name : {"plate", "flat_pad"}) {
    const auto result = PlanWithShipped(name, testing::FlatBarOnTable(), 4, 6, 80);

    ASSERT_TRUE(result.ok()) << name << ": " << result.status();
    found[name] = static_cast<int>(result->grasps.size());
    for (const GraspCandidate& g : result->grasps) {
      EXPECT_TRUE(g.collision_free) << name;
      EXPECT_NEAR(g.width, 0.020, 0.0015) << name;  // Across the bar's 20 mm.
      // The plate pads' tips end 2.5 mm past the grasp point along the approach (tilted members
      // turn about the jaw axis): they stay off the table.
      if (name == "plate") {
        EXPECT_LT(g.X_CG.translation().z() + 0.0025 * g.approach_C.z(), 0.5 - 0.001);
      }
    }
  }
  EXPECT_GE(found["plate"], 5);
  EXPECT_GT(found["plate"], found["flat_pad"]);
  std::printf("flat bar: %d grasps with plate pads, %d with flat_pad's\n", found["plate"],
              found["flat_pad"]);
}

// grippers/bar's pads are grippers/plate's cut from 20 to 10 mm wide (x). On the 6 mm flat bar a
// pad tilted 20° in its own plane drops its lower corner 1.7 mm instead of 3.4 mm, so the bar
// pads' tilted family members lift clear of the table and still touch the bar's side, and they
// have 50 mm of room along its 60 mm instead of 40. (Plan seeds 1-8, 80 ISF runs, up to 12
// grasps: the bar pads 12 on each seed, 5-8 of them tilted, after 4-12 runs; the plate pads 9 or
// 10, none tilted, after 5-38 runs. Seed 4: 12 with 7 tilted, against 10.)
TEST(GraspPlannerTest, NarrowerLowPadsTiltOnAFlatBarWhereWiderOnesCannot) {
  std::map<std::string, int> found, tilted;
  for (const auto& [name, half_x] : {std::pair{"bar", 0.005}, std::pair{"plate", 0.010}}) {
    const auto result = PlanWithShipped(name, testing::FlatBarOnTable(), 4, 12, 80);

    ASSERT_TRUE(result.ok()) << name << ": " << result.status();
    found[name] = static_cast<int>(result->grasps.size());
    for (const GraspCandidate& g : result->grasps) {
      EXPECT_TRUE(g.collision_free) << name;
      EXPECT_NEAR(g.width, 0.020, 0.0015) << name;  // Across the bar's 20 mm.
      // The bar's sides are not in the cloud: the pads rest on side completion's walls.
      EXPECT_GT(g.virtual_support, 0.9) << name;
      EXPECT_LE(g.virtual_support, 1.0) << name;
      if (g.family_tilt != 0.0) ++tilted[name];
      // Every corner of both pads' tips (2.5 mm past the grasp point along the approach) stays
      // 1 mm off the table (z = 0.5 m in this camera frame).
      for (const double x : {-half_x, half_x}) {
        for (const double y : {-0.5 * g.width, 0.5 * g.width}) {
          EXPECT_LT((g.X_CG * Eigen::Vector3d(x, y, 0.0025)).z(), 0.5 - 0.001)
              << name << " tilt " << g.family_tilt;
        }
      }
    }
  }
  EXPECT_GE(found["bar"], 11);
  EXPECT_GT(found["bar"], found["plate"]);
  EXPECT_GE(tilted["bar"], 3);
  EXPECT_EQ(tilted["plate"], 0);
  std::printf("flat bar: %d grasps (%d tilted) with bar pads, %d (%d) with plate's\n", found["bar"],
              tilted["bar"], found["plate"], tilted["plate"]);
}

// An S-hook lying on the table: two half rings of radii 8 and 16 mm (an 8 mm stroke), 14 mm
// tall, about (0, ±12 mm), the upper one on the −x side, the lower on the +x side; they meet on
// the camera's axis. Its top face and the table are seen with 0.8 mm of noise, its sides not at
// all (side completion makes them).
PointCloud SHookOnTable(uint64_t seed) {
  const double table_z = 0.5, top_z = 0.486, inner = 0.008, outer = 0.016, step = 0.001;
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 0.0008);
  std::vector<Eigen::Vector3d> p, n;
  for (double x = -0.035; x <= 0.035; x += step) {
    for (double y = -0.045; y <= 0.045; y += step) {
      const double centre_y = x <= 0.0 ? 0.012 : -0.012;
      const double r = std::hypot(x, y - centre_y);
      const bool on_hook = r >= inner && r <= outer;
      p.emplace_back(x, y, (on_hook ? top_z : table_z) + noise(random));
      n.emplace_back(0.0, 0.0, -1.0);
    }
  }
  PointCloud cloud = testing::CloudFrom(p, n);
  cloud.sensor_origin = Eigen::Vector3d::Zero();
  return cloud;
}

// A 10 mm plane pad (grippers/thin_pad) across the hook's 8 mm stroke meets its inner wall at the
// pad's edges and stands 1.8 mm off it at the middle, so its fits miss the 0.4 mm RMS bound; the
// 4 mm pads of grippers/narrow_pad stand 0.25 mm off and hold the stroke. Seed 4, 80 ISF runs:
// 10 grasps with narrow pads; 1 (9.0 mm wide) with thin ones, 32 of whose fits are poor.
TEST(GraspPlannerTest, NarrowPadsHoldACurvedStrokeThatWiderPadsCannot) {
  std::map<std::string, int> found;
  for (const std::string name : {"narrow_pad", "thin_pad"}) {
    const auto result = PlanWithShipped(name, SHookOnTable(5), 4, 10, 80);

    ASSERT_TRUE(result.ok()) << name << ": " << result.status();
    found[name] = static_cast<int>(result->grasps.size());
    for (const GraspCandidate& g : result->grasps) {
      EXPECT_TRUE(g.collision_free) << name;
      if (name != "narrow_pad") continue;  // (thin_pad's one grasp: 9.0 mm across.)
      EXPECT_NEAR(g.width, 0.008, 0.001);  // Across the stroke ...
      const Eigen::Vector3d& p = g.X_CG.translation();
      const Eigen::Vector3d centre(0.0, p.x() <= 0.0 ? 0.012 : -0.012, p.z());
      EXPECT_NEAR((p - centre).norm(), 0.012, 0.002);  // ... on its middle line,
      const Eigen::Vector3d radial = (p - centre).normalized();
      EXPECT_GT(std::abs(g.X_CG.linear().col(1).dot(radial)), std::cos(0.35));  // radially.
    }
    if (name == "thin_pad") {
      ASSERT_GT(result->rejections.count("poor_fit"), 0u);
      EXPECT_GT(result->rejections.at("poor_fit"), 10);
    }
  }
  EXPECT_GE(found["narrow_pad"], 5);
  EXPECT_GT(found["narrow_pad"], found["thin_pad"]);
  std::printf("S-hook: %d grasps with narrow pads, %d with thin_pad's\n", found["narrow_pad"],
              found["thin_pad"]);
}

// A 4 mm wall, 40 mm long (x) and 20 mm tall, standing on the table (a U-channel's base on its cut
// face), its sides seen with 0.1 mm of noise across them, to plan with grippers/thin_pad (seed 3).
struct WallWithThinPads {
  GripperModel gripper = *LoadGripper(testing::SourcePath("grippers/thin_pad"));
  GripperCollisionVolume volume = *GripperCollisionVolume::Create(gripper);

  PlanRequest Request(int max_grasps) const {
    return ShippedRequest(gripper, testing::BoxOnTable(0.020, 0.002, 0.48, 7, 0.0001), 3,
                          max_grasps, 60);
  }
  // Plans `a` and `b`; a failed plan fails the test and gives no grasps.
  std::pair<PlanResult, PlanResult> PlanBoth(const PlanRequest& a, const PlanRequest& b) const {
    const GraspPlanner planner;
    absl::StatusOr<PlanResult> ra = planner.Plan(gripper, volume, a);
    absl::StatusOr<PlanResult> rb = planner.Plan(gripper, volume, b);
    EXPECT_TRUE(ra.ok()) << ra.status();
    EXPECT_TRUE(rb.ok()) << rb.status();
    return {ra.ok() ? *std::move(ra) : PlanResult{}, rb.ok() ? *std::move(rb) : PlanResult{}};
  }
};

int CountGrasps(const PlanResult& r, const std::function<bool(const GraspCandidate&)>& which) {
  return static_cast<int>(std::count_if(r.grasps.begin(), r.grasps.end(), which));
}

bool Slid(const GraspCandidate& g) { return g.family_slide > 0.0; }

// Every grasp of `more` is across WallWithThinPads' wall and somewhere along it, and `more` holds
// more grasps and more slid ones than `fewer`; `what` names the comparison in the printed counts.
void ExpectMoreSlidGraspsAcrossTheWall(const PlanResult& more, const PlanResult& fewer,
                                       const char* what) {
  for (const GraspCandidate& g : more.grasps) {
    EXPECT_TRUE(g.collision_free);
    EXPECT_NEAR(g.width, 0.004, 0.0015);                   // Across the wall ...
    EXPECT_LT(std::abs(g.X_CG.translation().x()), 0.020);  // ... somewhere along it.
  }
  std::printf("%s: %zu grasps (%d slid) against %zu (%d)\n", what, more.grasps.size(),
              CountGrasps(more, Slid), fewer.grasps.size(), CountGrasps(fewer, Slid));
  EXPECT_GT(CountGrasps(more, Slid), CountGrasps(fewer, Slid));
  EXPECT_GT(more.grasps.size(), fewer.grasps.size());
}

// grippers/thin_pad slides each new pad fit along its wall and keeps copies whose RMS grew up to
// 3x and which keep half the fit's coverage; the planner's defaults (1.2x, 0.7: kept for grooves,
// which sink into a shaft's step) keep fewer. Seed 3: 6 grasps, 5 of them slid, against 5 with 4
// slid (4 with 3 before the RMS bound had its 0.2 mm floor).
TEST(GraspPlannerTest, ThinPadsSlideAlongAWallToItsOtherPlaces) {
  const WallWithThinPads wall;
  PlanRequest request = wall.Request(10);
  ASSERT_EQ(request.options.free_translation_max_rms_growth, 3.0);  // The YAML's.
  request.options.free_rotation_tilt_step = 0.0;  // Places, not tilts of one place.
  PlanRequest tight = request;
  tight.options.free_translation_max_rms_growth = 1.2;
  tight.options.free_translation_min_coverage = 0.7;

  const auto [slid, kept_tight] = wall.PlanBoth(request, tight);

  ExpectMoreSlidGraspsAcrossTheWall(slid, kept_tight, "4 mm wall, the YAML's bounds vs 1.2x / 0.7");
}

// On a noise-free surface a fit's RMS is about 0 (here 0.003 and 0.036 mm: the wall's sides come
// from side completion only, exact planes), and a bound of growth x RMS alone drops nearly every
// slid copy (their RMS 0.05-0.15 mm). The bound's absolute floor (free_translation_min_rms_bound,
// 0.2 mm) keeps them: seed 3, 6 grasps with 4 slid, against 4 with 1.
TEST(GraspPlannerTest, APadFitOnANoiseFreeWallStillSlides) {
  const WallWithThinPads wall;
  PlanRequest request = wall.Request(10);
  request.cloud = testing::BoxOnTable(0.020, 0.002, 0.48, 7);  // Sides hidden: completed.
  request.options.free_rotation_tilt_step = 0.0;
  ASSERT_GT(request.options.free_translation_min_rms_bound, 0.0);
  PlanRequest relative_only = request;
  relative_only.options.free_translation_min_rms_bound = 0.0;

  const auto [slid, relative] = wall.PlanBoth(request, relative_only);

  ExpectMoreSlidGraspsAcrossTheWall(slid, relative,
                                    "noise-free 4 mm wall, with the floor vs the relative bound");
}

// grippers/plate refuses pads that would squeeze a part out of the jaw (max_squeeze_angle 0.38
// rad, SqueezeAngle of each fit's level-0 pairs): on a 20 mm shaft lying on the table its pads
// close straight across the shaft's equator (3-7° off the surface normals, seed 1) and pass; a
// bound tighter than that refuses every fit, and says why.
TEST(GraspPlannerTest, PlatePadsThatWouldSqueezeAPartOffTheirSurfaceAreRefused) {
  const GripperModel plate = *LoadGripper(testing::SourcePath("grippers/plate"));
  const GripperCollisionVolume volume = *GripperCollisionVolume::Create(plate);
  const PlanRequest request = ShippedRequest(plate, testing::ShaftOnTable(), 1, 10, 200);
  ASSERT_EQ(request.options.max_squeeze_angle, 0.38);  // The YAML's.
  PlanRequest strict = request;
  strict.options.max_squeeze_angle = 0.01;
  strict.options.max_isf_runs = 40;
  const GraspPlanner planner;

  const auto across = planner.Plan(plate, volume, request);
  const auto refused = planner.Plan(plate, volume, strict);

  ASSERT_TRUE(across.ok()) << across.status();
  ASSERT_TRUE(refused.ok()) << refused.status();
  EXPECT_EQ(across->grasps.size(), 10u);
  for (const GraspCandidate& g : across->grasps) {
    EXPECT_NEAR(g.X_CG.translation().z(), 0.49, 0.002);  // At the shaft's axis height.
    EXPECT_NEAR(g.width, 0.020, 0.001);
  }
  EXPECT_TRUE(refused->grasps.empty());
  EXPECT_GT(refused->rejections.count("squeeze_angle"), 0u);
  EXPECT_THAT(refused->no_grasp_reason, ::testing::HasSubstr("squeeze the part out of the jaw"));
}

// A pad fit slid along a wall is tilted at each place it was slid to, as the fit itself is
// (tilt_slid_members, on by default): grasps both slid and tilted, which it did not make before.
TEST(GraspPlannerTest, SlidMembersAreTiltedToo) {
  const WallWithThinPads wall;
  const PlanRequest request = wall.Request(40);
  ASSERT_GT(request.options.free_rotation_tilt_step, 0.0);
  ASSERT_GT(request.options.free_translation_slide_step, 0.0);
  ASSERT_TRUE(request.options.tilt_slid_members);
  PlanRequest untilted = request;
  untilted.options.tilt_slid_members = false;

  const auto [with, plain] = wall.PlanBoth(request, untilted);

  const auto slid_and_tilted = [](const GraspCandidate& g) {
    return g.family_slide > 0.0 && g.family_tilt != 0.0;
  };
  for (const GraspCandidate& g : with.grasps) {
    EXPECT_TRUE(g.collision_free);
    EXPECT_NEAR(g.width, 0.004, 0.0015);
    EXPECT_LE(std::abs(g.family_tilt), request.options.free_rotation_max_tilt + 1e-9);
  }
  std::printf("4 mm wall: %zu grasps, %d slid and tilted; %zu, %d without tilt_slid_members\n",
              with.grasps.size(), CountGrasps(with, slid_and_tilted), plain.grasps.size(),
              CountGrasps(plain, slid_and_tilted));
  EXPECT_EQ(CountGrasps(plain, slid_and_tilted), 0);
  EXPECT_GT(CountGrasps(with, slid_and_tilted), 0);
  EXPECT_GT(with.grasps.size(), plain.grasps.size());
}

// A 20 mm cube 15 mm from a bin wall: upright, the flat pads' 50 x 70 mm palm meets the wall
// whichever way the jaw turns (a finger does not fit in the 5 mm between cube and wall, and
// with the jaw along the wall the palm reaches 25 mm across it). Turned about the jaw axis, the
// pads' normal, the palm leans away from the wall, and those members are grasps. (On the
// simulated bins most pad fits are too stiff for a free rotation: scene seeds 12-17 in
// docs/planner.md.)
TEST(GraspPlannerTest, FlatPadsBesideAWallLeanTheirPalmAwayFromIt) {
  const GripperModel gripper = *LoadGripper(testing::SourcePath("grippers/flat_pad"));
  const GripperCollisionVolume volume = *GripperCollisionVolume::Create(gripper);
  PlanRequest leaning =
      ShippedRequest(gripper, testing::BoxOnTable(0.010, 0.010, 0.480, 7), 3, 5, 80);
  BinModel bin = testing::BinOnTable();
  bin.X_CB.translation().x() = 0.5 * bin.inner_size.x() - 0.015;  // Inner wall at x = -15 mm.
  leaning.bin = bin;
  ASSERT_GT(leaning.options.collision_tilt_step, 0.0);  // On by default.
  // Where a pad's fit leaves it free to turn in its own plane, its free-rotation family tilts it
  // as well (here 20° and 40° members pass either way); without that family only the turns
  // off the obstacle are left.
  leaning.options.free_rotation_tilt_step = 0.0;
  // At this budget: 600 runs find an upright grasp the wall leaves room for.
  leaning.options.short_list_isf_runs = 0;
  PlanRequest upright = leaning;
  upright.options.collision_tilt_step = 0.0;
  const GraspPlanner planner;

  const absl::StatusOr<PlanResult> stood = planner.Plan(gripper, volume, upright);
  const absl::StatusOr<PlanResult> leant = planner.Plan(gripper, volume, leaning);

  ASSERT_TRUE(stood.ok()) << stood.status();
  ASSERT_TRUE(leant.ok()) << leant.status();
  EXPECT_TRUE(stood->grasps.empty());
  ASSERT_FALSE(leant->grasps.empty()) << leant->no_grasp_reason;
  for (const GraspCandidate& g : leant->grasps) {
    EXPECT_TRUE(g.collision_free);
    EXPECT_GE(std::abs(g.family_tilt), leaning.options.collision_tilt_step - 1e-9);
    // The palm (along -z_G from the grasp) leans toward +x, off the wall at -x.
    EXPECT_LT(g.X_CG.linear()(0, 2), -0.1);
    EXPECT_NEAR(g.width, 0.020, 0.002);
  }
}

TEST(GraspPlannerTest, WithoutABinGraspsApproachIntoTheTablePlane) {
  const Eigen::Isometry3d X_CW = testing::Pose({0.0, 0.03, 0.02}, {0.4363323129985824, 0, 0});
  PlanRequest request = ShaftRequest();
  request.cloud.points = X_CW * request.cloud.points;
  request.cloud.normals = X_CW.linear() * request.cloud.normals;
  request.cloud.sensor_origin = X_CW * Eigen::Vector3d::Zero();
  const Eigen::Vector3d into_table_C = X_CW.linear() * Eigen::Vector3d::UnitZ();
  const GraspPlanner planner;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_GE(result->grasps.size(), 1u) << result->no_grasp_reason;
  for (const GraspCandidate& g : result->grasps) {
    EXPECT_NEAR(std::acos(std::min(1.0, g.approach_C.dot(into_table_C))), std::abs(g.family_tilt),
                0.15)
        << "approach " << g.approach_C.transpose() << ", tilt " << g.family_tilt;
  }
}

TEST(GraspPlannerTest, SameSeedGivesTheSameGraspsWithOrWithoutAPool) {
  ThreadPool pool(2);
  const GraspPlanner pooled(&pool);
  const GraspPlanner inline_planner;

  const auto a = pooled.Plan(DefaultGripper(), DefaultVolume(), ShaftRequest(3));
  const auto b = inline_planner.Plan(DefaultGripper(), DefaultVolume(), ShaftRequest(3));

  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->grasps.size(), b->grasps.size());
  ASSERT_GE(a->grasps.size(), 1u);
  for (size_t i = 0; i < a->grasps.size(); ++i) {
    EXPECT_TRUE(a->grasps[i].X_CG.isApprox(b->grasps[i].X_CG, 1e-12)) << "grasp " << i;
    EXPECT_EQ(a->grasps[i].seed_index, b->grasps[i].seed_index);
  }
  EXPECT_EQ(a->isf_runs, b->isf_runs);
}

// A plan short of max_grasps after max_isf_runs goes on, once, to short_list_isf_runs: the
// same runs and grasps as a plan given that many from the start. One that fills its list first
// stops where it did.
TEST(GraspPlannerTest, AShortPlanGoesOnToTheShortListBudget) {
  const GraspPlanner planner;
  PlanRequest extended = ShaftRequest(3);
  extended.options.max_grasps = 50;  // More than the shaft gives: the list stays short.
  extended.options.max_isf_runs = 24;
  extended.options.short_list_isf_runs = 60;
  extended.options.skip_seeds_near_grasps = 0.0;  // Every proposed seed runs.
  PlanRequest whole = extended;
  whole.options.max_isf_runs = 60;
  whole.options.short_list_isf_runs = 0;
  PlanRequest full = ShaftRequest(3);
  full.options.max_grasps = 1;
  full.options.short_list_isf_runs = 600;

  const auto a = planner.Plan(DefaultGripper(), DefaultVolume(), extended);
  const auto b = planner.Plan(DefaultGripper(), DefaultVolume(), whole);
  const auto c = planner.Plan(DefaultGripper(), DefaultVolume(), full);

  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_TRUE(a->short_list_runs);
  EXPECT_FALSE(b->short_list_runs);
  EXPECT_EQ(a->isf_runs, 60);
  EXPECT_EQ(b->isf_runs, 60);
  ASSERT_EQ(a->grasps.size(), b->grasps.size());
  ASSERT_GE(a->grasps.size(), 2u);
  for (size_t i = 0; i < a->grasps.size(); ++i) {
    EXPECT_TRUE(a->grasps[i].X_CG.isApprox(b->grasps[i].X_CG, 1e-12)) << "grasp " << i;
  }
  EXPECT_EQ(c->grasps.size(), 1u);
  EXPECT_FALSE(c->short_list_runs);
  EXPECT_LT(c->isf_runs, full.options.max_isf_runs);
}

TEST(GraspPlannerTest, RecordsWhatBecameOfEveryIsfRunWhenAsked) {
  const GraspPlanner planner;
  PlanRequest request = ShaftRequest();
  request.options.max_isf_runs = 30;
  request.options.max_grasps = 100;  // Run the whole budget: some runs fail, some duplicate.

  const auto quiet = planner.Plan(DefaultGripper(), DefaultVolume(), request);
  request.record_seeds = true;
  const auto traced = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(quiet.ok() && traced.ok());
  EXPECT_TRUE(quiet->seed_outcomes.empty());
  ASSERT_EQ(static_cast<int>(traced->seed_outcomes.size()), traced->isf_runs);
  std::map<std::string, int> verdicts;
  int grasps = 0;
  for (const SeedOutcome& o : traced->seed_outcomes) {
    ++verdicts[o.verdict];
    grasps += (o.verdict == "accepted" ? 1 : 0) + o.family_accepted;
    if (o.verdict == "accepted" || o.verdict == "duplicate") {
      EXPECT_TRUE(o.fitted);
    }
    if (o.fitted) {
      EXPECT_GT(o.fit.width, 0.0) << o.verdict;
    }
    EXPECT_GE(o.seed.index, 0);
  }
  // Recording changes nothing, and the outcomes add up to the result's counts.
  EXPECT_EQ(traced->grasps.size(), quiet->grasps.size());
  EXPECT_EQ(grasps, static_cast<int>(traced->grasps.size()));
  EXPECT_EQ(verdicts["duplicate"], traced->duplicates);
  for (const auto& [reason, n] : traced->rejections) EXPECT_EQ(verdicts[reason], n) << reason;
  EXPECT_GT(verdicts["accepted"], 0);
}

TEST(GraspPlannerTest, SeedsStartingOnAnAcceptedGraspAreSkipped) {
  const GraspPlanner planner;
  PlanRequest skip = ShaftRequest();
  // Without slid members: they give the shaft's five grasps before any seed starts on one.
  skip.options.free_translation_slide_step = 0.0;
  PlanRequest run_all = skip;
  run_all.options.skip_seeds_near_grasps = 0.0;

  const auto skipped = planner.Plan(DefaultGripper(), DefaultVolume(), skip);
  const auto all = planner.Plan(DefaultGripper(), DefaultVolume(), run_all);

  ASSERT_TRUE(skipped.ok() && all.ok());
  EXPECT_GT(skipped->skipped_seeds, 0);
  EXPECT_EQ(all->skipped_seeds, 0);
  EXPECT_EQ(skipped->grasps.size(), all->grasps.size());
}

TEST(GraspPlannerTest, StopsAtTheDeadline) {
  const GraspPlanner planner;
  PlanControl control;
  control.deadline = control.start;  // Already passed when planning begins.

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), ShaftRequest(), {}, control);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->stop_reason, "deadline");
  EXPECT_EQ(result->isf_runs, 0);
}

TEST(GraspPlannerTest, CancelStopsBeforeTheNextBatch) {
  const GraspPlanner planner;
  std::atomic<bool> cancel{false};
  PlanControl control;
  control.cancel = &cancel;
  int streamed = 0;

  const auto result = planner.Plan(
      DefaultGripper(), DefaultVolume(), ShaftRequest(),
      [&](const GraspCandidate&) {
        ++streamed;
        cancel = true;
      },
      control);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->stop_reason, "cancelled");
  EXPECT_EQ(streamed, static_cast<int>(result->grasps.size()));
  EXPECT_LE(result->isf_runs, ShaftRequest().options.batch_size * 8);
}

// Appends a vertical plate of points (normals toward -y) at y = `y`, from x = x_min to x_max
// (default: the shaft's length and beyond) and from the table (z = 0.5) up to 30 mm above it.
PointCloud WithPlateAt(PointCloud cloud, double y, double x_min = -0.05, double x_max = 0.05) {
  std::vector<Eigen::Vector3d> plate;
  for (double x = x_min; x <= x_max + 1e-9; x += 0.001) {
    for (double z = 0.47; z <= 0.5; z += 0.001) plate.emplace_back(x, y, z);
  }
  const Eigen::Index n = cloud.size();
  const Eigen::Index m = static_cast<Eigen::Index>(plate.size());
  cloud.points.conservativeResize(3, n + m);
  cloud.normals.conservativeResize(3, n + m);
  for (Eigen::Index i = 0; i < m; ++i) {
    cloud.points.col(n + i) = plate[static_cast<size_t>(i)];
    cloud.normals.col(n + i) = -Eigen::Vector3d::UnitY();
  }
  cloud.width = static_cast<int>(n + m);
  cloud.height = 1;
  return cloud;
}

TEST(GraspPlannerTest, APlateWhereTheFingerMustGoRejectsEveryFitAsACollision) {
  // 14 mm from the shaft's axis: inside the space the fingers take (their backs reach 19 mm)
  // but clear of the grooves, so ISF still fits the shaft and the collision test must object.
  const GraspPlanner planner;
  PlanRequest request = ShaftRequest();
  request.cloud = WithPlateAt(request.cloud, 0.014);
  PlanRequest far = ShaftRequest();
  far.cloud = WithPlateAt(far.cloud, 0.045);

  const auto blocked = planner.Plan(DefaultGripper(), DefaultVolume(), request);
  const auto free = planner.Plan(DefaultGripper(), DefaultVolume(), far);

  ASSERT_TRUE(blocked.ok() && free.ok());
  EXPECT_TRUE(blocked->grasps.empty());
  EXPECT_THAT(blocked->no_grasp_reason, ::testing::HasSubstr("collides"));
  EXPECT_GE(free->grasps.size(), 1u) << free->no_grasp_reason;
}

TEST(GraspPlannerTest, GraspsWithoutApproachMarginRankAfterThoseWithIt) {
  // A plate along the shaft's x > 0 half, 22.5 mm from its axis: 1.5 mm behind the back of the
  // opened +y finger there (21 mm), so within the 3 mm approach margin but not in the way.
  const GraspPlanner planner;
  PlanRequest request = ShaftRequest();
  request.cloud = WithPlateAt(request.cloud, 0.0225, 0.0, 0.05);
  // 30, not 10: on this noise-free shaft one fit's slid and tilted members fill 10 grasps on one
  // side of the plate's end.
  request.options.max_grasps = 30;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(result.ok()) << result.status();
  int level_clear = 0, level_tight = 0;
  bool seen_tight = false;
  for (const GraspCandidate& g : result->grasps) {
    EXPECT_FALSE(seen_tight && g.clear_approach) << "a clear grasp ranked after a tight one";
    seen_tight = seen_tight || !g.clear_approach;
    if (g.family_tilt != 0.0) continue;  // Tilted fingers come nearer the table either way.
    const double x = g.X_CG.translation().x();
    if (x > 0.005) {  // Fingers beside the plate.
      EXPECT_FALSE(g.clear_approach) << "x " << x;
      ++level_tight;
    } else if (x < -0.012) {  // Fingers and margin clear of its end.
      EXPECT_TRUE(g.clear_approach) << "x " << x;
      ++level_clear;
    }
  }
  EXPECT_GE(level_clear, 1);
  EXPECT_GE(level_tight, 1);
}

TEST(GraspPlannerTest, ATableAloneGivesNoGraspAndSaysWhy) {
  const GraspPlanner planner;
  PlanRequest request = ShaftRequest();
  request.cloud = testing::TableOnly();
  request.options.max_isf_runs = 40;
  request.options.short_list_isf_runs = 0;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_TRUE(result->grasps.empty());
  EXPECT_THAT(result->no_grasp_reason, ::testing::HasSubstr("no grasp found in 40 ISF runs"));
}

TEST(GraspPlannerTest, TracedRunsThatLoseTheSurfaceSayWhereIsfLostIt) {
  const GraspPlanner planner;
  PlanRequest request = ShaftRequest();
  request.cloud = testing::TableOnly();
  request.options.max_isf_runs = 40;
  request.record_seeds = true;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(result.ok()) << result.status();
  int lost = 0;
  for (const SeedOutcome& o : result->seed_outcomes) {
    if (o.verdict.rfind("isf:", 0) != 0) continue;
    ++lost;
    // "level L iteration I: <outcome> (a + b pairs)" or "final pose: <outcome>".
    EXPECT_THAT(o.detail, ::testing::HasSubstr(o.verdict.substr(4))) << o.verdict;
    EXPECT_THAT(o.detail, ::testing::ContainsRegex("^(level [0-9]+ iteration [0-9]+|final pose)"))
        << o.detail;
  }
  EXPECT_GT(lost, 0);
}

TEST(GraspPlannerTest, AnEmptyBinGivesNoGraspAndSaysSo) {
  // The table as the floor of a 0.25 m bin, nothing on it: the end of a batch, not a bad request.
  const GraspPlanner planner;
  PlanRequest request = ShaftRequest();
  request.cloud = testing::TableOnly();
  request.bin = testing::BinOnTable();
  PlanRequest roi_off_the_bin = request;
  roi_off_the_bin.roi_C = AlignedBox{{1.0, 1.0, 0.4}, {1.1, 1.1, 0.6}};
  int called = 0;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), request,
                                   [&](const GraspCandidate&) { ++called; });
  const auto off = planner.Plan(DefaultGripper(), DefaultVolume(), roi_off_the_bin);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_TRUE(result->grasps.empty());
  EXPECT_EQ(called, 0);
  EXPECT_EQ(result->stop_reason, "empty_bin");
  EXPECT_EQ(result->isf_runs, 0);
  EXPECT_THAT(result->no_grasp_reason, ::testing::HasSubstr("nothing to grasp"));
  EXPECT_THAT(result->no_grasp_reason, ::testing::HasSubstr("lie on its floor"));
  // A region of interest that misses the cloud is still the caller's mistake.
  EXPECT_EQ(off.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(off.status().message()), ::testing::HasSubstr("region of interest"));
}

TEST(GraspPlannerTest, APartThinnerThanTheStrokeIsNamedAsTheReason) {
  // A 6 mm plate, 0.5 m in front of the camera, against the 10-30 mm jaw: many seeds never find
  // a surface, but the fits that converge stop at the width limit, and that is what the user
  // needs to hear.
  const GraspPlanner planner;
  PlanRequest request = ShaftRequest();
  request.cloud = testing::SlabFaces(0.006, 0.06, 0.001);
  request.cloud.points.colwise() += Eigen::Vector3d(0.0, 0.0, 0.5);
  request.cloud.sensor_origin = Eigen::Vector3d::Zero();
  request.options.max_isf_runs = 60;

  const auto result = planner.Plan(DefaultGripper(), DefaultVolume(), request);

  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_TRUE(result->grasps.empty());
  EXPECT_GT(result->rejections.count("width_limit"), 0u);
  EXPECT_THAT(result->no_grasp_reason, ::testing::HasSubstr("stroke"));
}

TEST(GraspPlannerTest, BadInputIsAnErrorNamingIt) {
  const GraspPlanner planner;
  PlanRequest empty_roi = ShaftRequest();
  empty_roi.roi_C = AlignedBox{{1.0, 1.0, 1.0}, {1.1, 1.1, 1.1}};
  PlanRequest bad_options = ShaftRequest();
  bad_options.options.max_grasps = 0;

  const auto roi = planner.Plan(DefaultGripper(), DefaultVolume(), empty_roi);
  const auto options = planner.Plan(DefaultGripper(), DefaultVolume(), bad_options);

  EXPECT_EQ(roi.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(roi.status().message()), ::testing::HasSubstr("region of interest"));
  EXPECT_THAT(std::string(options.status().message()), ::testing::HasSubstr("max_grasps"));
}

TEST(GraspPlannerTest, BadRankingOptionsAreErrorsNamingTheValue) {
  const GraspPlanner planner;
  PlanRequest zero_rms = ShaftRequest();
  zero_rms.options.score_rms = 0.0;
  PlanRequest negative_margin = ShaftRequest();
  negative_margin.options.collision.approach_margin = -0.001;
  PlanRequest negative_squeeze = ShaftRequest();
  negative_squeeze.options.max_squeeze_angle = -0.1;

  const auto rms = planner.Plan(DefaultGripper(), DefaultVolume(), zero_rms);
  const auto margin = planner.Plan(DefaultGripper(), DefaultVolume(), negative_margin);
  const auto squeeze = planner.Plan(DefaultGripper(), DefaultVolume(), negative_squeeze);

  EXPECT_EQ(rms.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(rms.status().message()), ::testing::HasSubstr("score_rms must be > 0"));
  EXPECT_EQ(margin.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(margin.status().message()), ::testing::HasSubstr("-0.001"));
  EXPECT_EQ(squeeze.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(
      std::string(squeeze.status().message()),
      ::testing::AllOf(::testing::HasSubstr("max_squeeze_angle"), ::testing::HasSubstr("-0.1")));
}

TEST(GraspPlannerTest, BadSideCompletionOptionsAreErrorsNamingTheValue) {
  const GraspPlanner planner;
  PlanRequest zero_cell = ShaftRequest();
  zero_cell.options.scene.side_completion.cell = 0.0;
  PlanRequest bad_band = ShaftRequest();
  bad_band.options.scene.side_completion.lean_band_far = 0.001;  // Inside lean_band_near.

  const auto cell = planner.Plan(DefaultGripper(), DefaultVolume(), zero_cell);
  const auto band = planner.Plan(DefaultGripper(), DefaultVolume(), bad_band);

  EXPECT_EQ(cell.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(cell.status().message()),
              ::testing::HasSubstr("scene.side_completion needs cell"));
  EXPECT_EQ(band.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(band.status().message()),
              ::testing::AllOf(::testing::HasSubstr("lean_band_near < lean_band_far"),
                               ::testing::HasSubstr("0.0015, 0.001")));
}

TEST(GraspPlannerTest, PadAlignmentLeavesCurvedFingertipsAndRefusesBadTurns) {
  const GraspPlanner planner;
  PlanRequest grooves = ShaftRequest();
  grooves.options.align_pads = true;
  PlanRequest wide_turn = ShaftRequest();
  wide_turn.options.align_pads = true;
  wide_turn.options.pad_alignment.max_turn = 2.0;

  const auto plain = planner.Plan(DefaultGripper(), DefaultVolume(), ShaftRequest());
  const auto curved = planner.Plan(DefaultGripper(), DefaultVolume(), grooves);
  const auto turn = planner.Plan(DefaultGripper(), DefaultVolume(), wide_turn);

  // The groove gripper has no flat pads: its plan is the one without the setting.
  ASSERT_TRUE(plain.ok()) << plain.status();
  ASSERT_TRUE(curved.ok()) << curved.status();
  ASSERT_EQ(curved->grasps.size(), plain->grasps.size());
  for (size_t i = 0; i < plain->grasps.size(); ++i) {
    EXPECT_TRUE(curved->grasps[i].X_CG.isApprox(plain->grasps[i].X_CG)) << "grasp " << i;
  }
  EXPECT_EQ(turn.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(
      std::string(turn.status().message()),
      ::testing::AllOf(::testing::HasSubstr("align_pads_max_turn"), ::testing::HasSubstr("2")));
}

TEST(GraspPlannerTest, BadCollisionTiltsAreErrorsNamingTheValue) {
  const GraspPlanner planner;
  PlanRequest negative_step = ShaftRequest();
  negative_step.options.collision_tilt_step = -0.1;
  PlanRequest past_square = ShaftRequest();
  past_square.options.collision_tilt_max = 2.0;

  const auto step = planner.Plan(DefaultGripper(), DefaultVolume(), negative_step);
  const auto max = planner.Plan(DefaultGripper(), DefaultVolume(), past_square);

  EXPECT_EQ(step.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(
      std::string(step.status().message()),
      ::testing::AllOf(::testing::HasSubstr("collision_tilt_step"), ::testing::HasSubstr("-0.1")));
  EXPECT_EQ(max.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(
      std::string(max.status().message()),
      ::testing::AllOf(::testing::HasSubstr("collision_tilt_max"), ::testing::HasSubstr("2")));
}

TEST(GraspPlannerTest, BadSlideOptionsAreErrorsNamingTheValue) {
  const GraspPlanner planner;
  PlanRequest negative_step = ShaftRequest();
  negative_step.options.free_translation_slide_step = -0.006;
  PlanRequest shrinking_rms = ShaftRequest();
  shrinking_rms.options.free_translation_max_rms_growth = 0.5;
  PlanRequest wide_angle = ShaftRequest();
  wide_angle.options.free_translation_approach_angle = 2.0;
  PlanRequest negative_bound = ShaftRequest();
  negative_bound.options.free_translation_min_rms_bound = -0.0002;

  const auto step = planner.Plan(DefaultGripper(), DefaultVolume(), negative_step);
  const auto rms = planner.Plan(DefaultGripper(), DefaultVolume(), shrinking_rms);
  const auto angle = planner.Plan(DefaultGripper(), DefaultVolume(), wide_angle);
  const auto bound = planner.Plan(DefaultGripper(), DefaultVolume(), negative_bound);

  EXPECT_EQ(step.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(step.status().message()),
              ::testing::AllOf(::testing::HasSubstr("free_translation_slide_step"),
                               ::testing::HasSubstr("-0.006")));
  EXPECT_EQ(rms.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(rms.status().message()),
              ::testing::AllOf(::testing::HasSubstr("free_translation_max_rms_growth"),
                               ::testing::HasSubstr("0.5")));
  EXPECT_EQ(angle.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(angle.status().message()),
              ::testing::AllOf(::testing::HasSubstr("free_translation_approach_angle"),
                               ::testing::HasSubstr(" 2")));
  EXPECT_EQ(bound.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(bound.status().message()),
              ::testing::AllOf(::testing::HasSubstr("free_translation_min_rms_bound"),
                               ::testing::HasSubstr("-0.0002")));
}

}  // namespace
}  // namespace fitgrasp
