#include "core/sim/object_library.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"

#include "core/geometry/mesh_primitives.h"
#include "core/sim/part_builders.h"

namespace fitgrasp {
namespace {

// Parts are drawn in millimetres below and scaled to metres once.
constexpr double kMm = 1e-3;
constexpr double kPi = std::numbers::pi;
constexpr int kSamples = 48;  // Angular samples of turned parts (a multiple of 12: exact hexagons).

using Builder = std::function<absl::StatusOr<TriangleMesh>()>;
using RadiiZ = std::vector<std::pair<double, double>>;  // (z, r) pairs, mm.

struct Entry {
  LibraryObjectInfo info;  // Millimetres until scaled.
  Builder build;           // Millimetres.
};

// A turned solid from (z, r) pairs.
absl::StatusOr<TriangleMesh> Turned(const RadiiZ& zr, double shift_z) {
  std::vector<StackSection> sections;
  for (const auto& [z, r] : zr) sections.push_back({z + shift_z, CircleRadii(r, kSamples), {}});
  return StackSections(sections);
}

// A turned part with a through bore of radius `bore`.
absl::StatusOr<TriangleMesh> TurnedHollow(const RadiiZ& zr, double bore, double shift_z) {
  std::vector<StackSection> sections;
  for (const auto& [z, r] : zr) {
    sections.push_back({z + shift_z, CircleRadii(r, kSamples), CircleRadii(bore, kSamples)});
  }
  return StackSections(sections);
}

std::vector<double> Hex(double across_flats) { return PolygonRadii(across_flats, 6, kSamples); }

std::vector<double> Square(double side) { return PolygonRadii(side, 4, kSamples); }

// Element-wise min(radii, cap): a chamfer cutting the corners of a polygon.
std::vector<double> Capped(std::vector<double> radii, double cap) {
  for (double& r : radii) r = std::min(r, cap);
  return radii;
}

// A prism of `outline` (x, y) extruded from z = -thickness/2 to +thickness/2.
absl::StatusOr<TriangleMesh> Plate(const std::vector<Eigen::Vector2d>& outline, double thickness) {
  return ExtrudePolygon(outline, -0.5 * thickness, 0.5 * thickness);
}

GraspFeature Feature(std::string description, const Eigen::Vector3d& p, const Eigen::Vector3d& axis,
                     double width) {
  return {std::move(description), p, axis.normalized(), width};
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

void AddShafts(std::vector<Entry>* e) {
  e->push_back({{"shaft_d20_l80", "plain shaft, 20 mm x 80 mm", "shaft",
                 Feature("shaft diameter 20 mm", {0, 0, 0}, kX, 20)},
                [] {
                  return Turned({{-40, 9.2}, {-39.2, 10}, {39.2, 10}, {40, 9.2}}, 0);
                }});
  e->push_back({{"shaft_d16_l110", "plain shaft, 16 mm x 110 mm", "shaft",
                 Feature("shaft diameter 16 mm", {0, 0, 0}, kX, 16)},
                [] {
                  return Turned({{-55, 7.4}, {-54.4, 8}, {54.4, 8}, {55, 7.4}}, 0);
                }});
  e->push_back({{"keyed_shaft_d18_l90", "shaft with keyway, 18 mm x 90 mm", "shaft",
                 Feature("shaft diameter 18 mm, across the keyway", {0, 0, 0}, kY, 18)},
                [] {
                  const double r = 9, half = 2.5, depth = 3;
                  const double a0 = std::asin(half / r);
                  std::vector<Eigen::Vector2d> outline = ArcPoints({0, 0}, r, a0, 2 * kPi - a0, 60);
                  outline.emplace_back(r - depth, -half);
                  outline.emplace_back(r - depth, half);
                  return ExtrudePolygon(outline, -45, 45);
                }});
  e->push_back(
      {{"stepped_shaft_12_20_28", "stepped shaft, 12/20/28 mm, 63 mm", "stepped_shaft",
        Feature("body diameter 20 mm", {0, 0, 3.5}, kX, 20)},
       [] {
         return Turned(
             {{0, 5.5}, {0.5, 6}, {15, 6}, {15, 10}, {55, 10}, {55, 14}, {62.5, 14}, {63, 13.5}},
             -31.5);
       }});
  e->push_back(
      {{"stepped_shaft_16_24_16", "stepped shaft, 16/24/16 mm, 90 mm", "stepped_shaft",
        Feature("middle diameter 24 mm", {0, 0, 0}, kX, 24)},
       [] {
         return Turned(
             {{0, 7.4}, {0.6, 8}, {25, 8}, {25, 12}, {65, 12}, {65, 8}, {89.4, 8}, {90, 7.4}}, -45);
       }});
  e->push_back({{"hex_bar_af19_l90", "hexagon bar, 19 mm across flats, 90 mm", "bar",
                 Feature("across flats 19 mm", {0, 0, 0}, kX, 19)},
                [] {
                  return StackSections({{-45, Hex(19), {}}, {45, Hex(19), {}}});
                }});
  e->push_back({{"square_bar_16_l90", "square bar, 16 mm, 90 mm", "bar",
                 Feature("side 16 mm", {0, 0, 0}, kX, 16)},
                [] {
                  return StackSections({{-45, Square(16), {}}, {45, Square(16), {}}});
                }});
}

void AddPinsAndBolts(std::vector<Entry>* e) {
  e->push_back({{"dowel_pin_d12_l45", "dowel pin, 12 mm x 45 mm", "pin",
                 Feature("pin diameter 12 mm", {0, 0, 0}, kX, 12)},
                [] {
                  return Turned({{-22.5, 5.3}, {-21.8, 6}, {21.8, 6}, {22.5, 5.3}}, 0);
                }});
  e->push_back({{"clevis_pin_d14_l55", "clevis pin with head and clip groove, 14 mm", "pin",
                 Feature("shank diameter 14 mm", {0, 0, 0}, kX, 14)},
                [] {
                  return Turned({{0, 10.5},
                                 {0.5, 11},
                                 {5, 11},
                                 {5, 7},
                                 {49, 7},
                                 {49, 6.2},
                                 {51, 6.2},
                                 {51, 7},
                                 {54.4, 7},
                                 {55, 6.4}},
                                -27.5);
                }});
  e->push_back({{"hex_bolt_m12_l50", "hexagon bolt M12 x 50", "bolt",
                 Feature("shank diameter 12 mm", {0, 0, 5}, kX, 12)},
                [] {
                  return StackSections({{-25, Capped(Hex(19), 10.4), {}},
                                        {-24.4, Hex(19), {}},
                                        {-17, Hex(19), {}},
                                        {-17, CircleRadii(6, kSamples), {}},
                                        {24.2, CircleRadii(6, kSamples), {}},
                                        {25, CircleRadii(5.2, kSamples), {}}});
                }});
  e->push_back({{"hex_bolt_m16_l70", "hexagon bolt M16 x 70", "bolt",
                 Feature("shank diameter 16 mm", {0, 0, 5}, kX, 16)},
                [] {
                  return StackSections({{-35, Capped(Hex(24), 13.1), {}},
                                        {-34.3, Hex(24), {}},
                                        {-25, Hex(24), {}},
                                        {-25, CircleRadii(8, kSamples), {}},
                                        {34, CircleRadii(8, kSamples), {}},
                                        {35, CircleRadii(7, kSamples), {}}});
                }});
  e->push_back(
      {{"carriage_bolt_m12_l60", "carriage bolt M12 x 60, dome head 26 mm", "bolt",
        Feature("shank diameter 12 mm", {0, 0, 5}, kX, 12)},
       [] {
         // Dome: a spherical cap of base radius 13 and height 5.5 on a 1.5 mm rim.
         const double a = 13, h = 5.5;
         const double R = (a * a + h * h) / (2 * h);
         const double top = -34, zc = top + R;
         std::vector<StackSection> s;
         for (int i = 0; i <= 6; ++i) {
           const double z = top + 0.3 + (h - 0.3) * i / 6.0;
           s.push_back({z, CircleRadii(std::sqrt(R * R - (z - zc) * (z - zc)), kSamples), {}});
         }
         s.push_back({-27, CircleRadii(13, kSamples), {}});
         s.push_back({-27, Square(12), {}});
         s.push_back({-20, Square(12), {}});
         s.push_back({-20, CircleRadii(6, kSamples), {}});
         s.push_back({32.3, CircleRadii(6, kSamples), {}});
         s.push_back({33, CircleRadii(5.3, kSamples), {}});
         return StackSections(s);
       }});
}

void AddNutsWashersRings(std::vector<Entry>* e) {
  auto nut = [](double af, double thickness, double bore) {
    const double chamfer = 0.5 * af * 1.085;
    const double t = 0.5 * thickness;
    const std::vector<double> b = CircleRadii(bore, kSamples);
    return StackSections({{-t, Capped(Hex(af), chamfer), b},
                          {-t + 0.8, Hex(af), b},
                          {t - 0.8, Hex(af), b},
                          {t, Capped(Hex(af), chamfer), b}});
  };
  e->push_back(
      {{"hex_nut_m16", "hexagon nut M16", "nut", Feature("across flats 24 mm", {10, 0, 0}, kX, 24)},
       [nut] { return nut(24, 13, 8); }});
  e->push_back(
      {{"hex_nut_m12", "hexagon nut M12", "nut", Feature("across flats 19 mm", {8, 0, 0}, kX, 19)},
       [nut] { return nut(19, 10, 6); }});
  e->push_back({{"flange_nut_m12", "hexagon flange nut M12", "nut",
                 Feature("across flats 18 mm", {7.5, 0, 1.5}, kX, 18)},
                [] {
                  const std::vector<double> b = CircleRadii(6, kSamples);
                  return StackSections({{-6, CircleRadii(12.3, kSamples), b},
                                        {-5.3, CircleRadii(13, kSamples), b},
                                        {-3.5, CircleRadii(13, kSamples), b},
                                        {-3, CircleRadii(12.4, kSamples), b},
                                        {-3, Hex(18), b},
                                        {5.4, Hex(18), b},
                                        {6, Capped(Hex(18), 9.8), b}});
                }});
  e->push_back({{"flat_washer_m16", "flat washer M16, 28 mm", "washer",
                 Feature("outer diameter 28 mm", {11, 0, 0}, kX, 28)},
                [] {
                  return TurnedHollow({{-1.5, 14}, {1.5, 14}}, 8.5, 0);
                }});
  e->push_back({{"fender_washer_m10", "fender washer M10, 26 mm", "washer",
                 Feature("outer diameter 26 mm", {9, 0, 0}, kX, 26)},
                [] {
                  return TurnedHollow({{-1, 13}, {1, 13}}, 5.25, 0);
                }});
  e->push_back({{"bearing_ring_26x18x10", "bearing ring 26/18 x 10 mm", "ring",
                 Feature("outer diameter 26 mm", {11, 0, 0}, kX, 26)},
                [] {
                  std::vector<StackSection> s;
                  const RadiiZ outer = {{-5, 12.5}, {-4.5, 13}, {4.5, 13}, {5, 12.5}};
                  const std::vector<double> inner = {9.5, 9, 9, 9.5};
                  for (size_t i = 0; i < outer.size(); ++i) {
                    s.push_back({outer[i].first, CircleRadii(outer[i].second, kSamples),
                                 CircleRadii(inner[i], kSamples)});
                  }
                  return StackSections(s);
                }});
  e->push_back({{"o_ring_28x6", "O-ring 28 mm x 6 mm section", "ring",
                 Feature("outer diameter 28 mm", {11, 0, 0}, kX, 28)},
                [] {
                  return RevolveProfile(ArcPoints({11, 0}, 3, 0, 2 * kPi * 23 / 24, 23), kSamples);
                }});
}

void AddTubesSpacersConnectors(std::vector<Entry>* e) {
  e->push_back({{"round_tube_d22_l90", "round tube 22 x 3 mm, 90 mm", "tube",
                 Feature("outer diameter 22 mm", {9.5, 0, 0}, kX, 22)},
                [] {
                  return TurnedHollow({{-45, 11}, {45, 11}}, 8, 0);
                }});
  e->push_back(
      {{"square_tube_20_l80", "square tube 20 x 2 mm, 80 mm", "tube",
        Feature("side 20 mm", {9, 0, 0}, kX, 20)},
       [] {
         return StackSections({{-40, Square(20), Square(16)}, {40, Square(20), Square(16)}});
       }});
  e->push_back({{"hex_standoff_af17_l30", "hexagon standoff 17 mm, 30 mm", "spacer",
                 Feature("across flats 17 mm", {5, 0, 0}, kX, 17)},
                [] {
                  const std::vector<double> b = CircleRadii(2.5, kSamples);
                  return StackSections({{-15, Hex(17), b}, {15, Hex(17), b}});
                }});
  e->push_back({{"round_spacer_d20_l25", "round spacer 20/10.5 x 25 mm", "spacer",
                 Feature("outer diameter 20 mm", {7.5, 0, 0}, kX, 20)},
                [] {
                  return TurnedHollow({{-12.5, 10}, {12.5, 10}}, 5.25, 0);
                }});
  e->push_back(
      {{"flanged_bushing_18_26", "flanged bushing 18 mm, flange 26 mm", "bushing",
        Feature("body diameter 18 mm", {7.5, 0, 1}, kX, 18)},
       [] {
         return TurnedHollow({{0, 12.6}, {0.4, 13}, {3, 13}, {3, 9}, {21.5, 9}, {22, 8.5}}, 6, -11);
       }});
  e->push_back({{"hose_barb_connector", "double hose barb connector, hexagon collar 20 mm",
                 "connector", Feature("collar across flats 20 mm", {6.5, 0, 0}, kX, 20)},
                [] {
                  const std::vector<double> b = CircleRadii(3, kSamples);
                  std::vector<StackSection> s;
                  const RadiiZ barbs = {{0, 4.5}, {4, 6.2},  {4, 5},  {8, 6.2},
                                        {8, 5},   {12, 6.2}, {12, 5}, {16, 5}};
                  for (const auto& [z, r] : barbs)
                    s.push_back({z - 20, CircleRadii(r, kSamples), b});
                  s.push_back({-4, Hex(20), b});
                  s.push_back({4, Hex(20), b});
                  for (auto it = barbs.rbegin(); it != barbs.rend(); ++it) {
                    s.push_back({20 - it->first, CircleRadii(it->second, kSamples), b});
                  }
                  return StackSections(s);
                }});
  e->push_back(
      {{"pipe_coupling_d26", "pipe coupling 26/24 mm, bore 18 mm", "connector",
        Feature("sleeve diameter 24 mm", {10.5, 0, 0}, kX, 24)},
       [] {
         return TurnedHollow(
             {{0, 12.5}, {0.5, 13}, {10, 13}, {10, 12}, {30, 12}, {30, 13}, {39.5, 13}, {40, 12.5}},
             9, -20);
       }});
  e->push_back({{"v_pulley_d28", "V-belt pulley 28 mm", "pulley",
                 Feature("rim diameter 28 mm", {9, 0, -6.75}, kX, 28)},
                [] {
                  return TurnedHollow(
                      {{0, 13.5}, {0.5, 14}, {4, 14}, {9, 10.5}, {14, 14}, {17.5, 14}, {18, 13.5}},
                      4, -9);
                }});
  e->push_back({{"mushroom_knob", "mushroom knob, stem 14 mm", "knob",
                 Feature("stem diameter 14 mm", {0, 0, -6}, kX, 14)},
                [] {
                  return Turned({{0, 6.5},
                                 {0.5, 7},
                                 {18, 7},
                                 {18, 15},
                                 {22, 15},
                                 {25, 14},
                                 {27.5, 12},
                                 {29, 9},
                                 {30, 5.5}},
                                -15);
                }});
}

void AddProfilesAndBrackets(std::vector<Entry>* e) {
  e->push_back({{"l_profile_40x30x5_w24", "L-profile 40 x 30 x 5 mm, cut 24 mm", "l_profile",
                 Feature("cut length 24 mm", {20, 2.5, 0}, kZ, 24)},
                [] {
                  return Plate({{0, 0}, {40, 0}, {40, 5}, {5, 5}, {5, 30}, {0, 30}}, 24);
                }});
  e->push_back(
      {{"u_channel_40x25x4_w22", "U-channel 40 x 25 x 4 mm, cut 22 mm", "u_profile",
        Feature("cut length 22 mm", {20, 2, 0}, kZ, 22)},
       [] {
         return Plate({{0, 0}, {40, 0}, {40, 25}, {36, 25}, {36, 4}, {4, 4}, {4, 25}, {0, 25}}, 22);
       }});
  e->push_back(
      {{"t_profile_30x30x5_w20", "T-profile 30 x 30 x 5 mm, cut 20 mm", "t_profile",
        Feature("cut length 20 mm", {0, 27.5, 0}, kZ, 20)},
       [] {
         return Plate(
             {{-2.5, 0}, {2.5, 0}, {2.5, 25}, {15, 25}, {15, 30}, {-15, 30}, {-15, 25}, {-2.5, 25}},
             20);
       }});
  e->push_back(
      {{"angle_bracket_40x40x5_w20", "angle bracket with gusset, 40 x 40 x 5 mm, 20 mm wide",
        "bracket", Feature("bracket width 20 mm", {20, 2.5, 0}, kZ, 20)},
       [] {
         return Plate({{0, 0}, {40, 0}, {40, 5}, {15, 5}, {5, 15}, {5, 40}, {0, 40}}, 20);
       }});
  e->push_back({{"z_bracket_36x25x4_w18", "Z-bracket 36 x 25 x 4 mm, 18 mm wide", "bracket",
                 Feature("bracket width 18 mm", {10, 2, 0}, kZ, 18)},
                [] {
                  return Plate(
                      {{0, 0}, {20, 0}, {20, 21}, {36, 21}, {36, 25}, {16, 25}, {16, 4}, {0, 4}},
                      18);
                }});
  e->push_back({{"flat_bar_60x20x6", "flat bar 60 x 20 x 6 mm", "flat_bar",
                 Feature("bar width 20 mm", {0, 0, 0}, kY, 20)},
                []() -> absl::StatusOr<TriangleMesh> {
                  return MakeBoxMesh({60, 20, 6});
                }});
  e->push_back(
      {{"link_plate_70x22x8", "link plate with round ends, 70 x 22 x 8 mm", "link",
        Feature("plate width 22 mm", {0, 0, 0}, kY, 22)},
       [] {
         std::vector<Eigen::Vector2d> outline = ArcPoints({24, 0}, 11, -kPi / 2, kPi / 2, 16);
         const std::vector<Eigen::Vector2d> left =
             ArcPoints({-24, 0}, 11, kPi / 2, 3 * kPi / 2, 16);
         outline.insert(outline.end(), left.begin(), left.end());
         return Plate(outline, 8);
       }});
}

void AddGearsHooksHandles(std::vector<Entry>* e) {
  e->push_back({{"spur_gear_z12_m2", "spur gear z12 m2, 10 mm face, 8 mm bore", "gear",
                 Feature("tip diameter 28 mm", {9, 0, 0}, kX, 28)},
                [] {
                  const std::vector<double> g = GearRadii(12, 2, 96);
                  const std::vector<double> b = CircleRadii(4, 96);
                  return StackSections({{-5, g, b}, {5, g, b}});
                }});
  e->push_back({{"pinion_z10_m2_w18", "pinion z10 m2, 18 mm face", "gear",
                 Feature("tip diameter 24 mm", {0, 0, 0}, kX, 24)},
                [] {
                  const std::vector<double> g = GearRadii(10, 2, 80);
                  return StackSections({{-9, g, {}}, {9, g, {}}});
                }});
  e->push_back({{"j_hook_w12", "J-hook, 12 mm stroke, 10 mm thick", "hook",
                 Feature("shank width 12 mm", {0, 40, 0}, kX, 12)},
                [] {
                  std::vector<Eigen::Vector2d> path = {{0, 60}};
                  const std::vector<Eigen::Vector2d> arc = ArcPoints({14, 0}, 14, kPi, 2 * kPi, 24);
                  path.insert(path.end(), arc.begin(), arc.end());
                  path.push_back({28, 12});
                  return Plate(StrokeOutline(path, 12), 10);
                }});
  e->push_back({{"s_hook_w8_t14", "S-hook, 8 mm stroke, 14 mm thick", "hook",
                 Feature("hook thickness 14 mm", {0, 0, 0}, kZ, 14)},
                [] {
                  std::vector<Eigen::Vector2d> path =
                      ArcPoints({0, 12}, 12, 50 * kPi / 180, 3 * kPi / 2, 30);
                  const std::vector<Eigen::Vector2d> lower =
                      ArcPoints({0, -12}, 12, kPi / 2, -130 * kPi / 180, 30);
                  path.insert(path.end(), lower.begin() + 1, lower.end());
                  return Plate(StrokeOutline(path, 8), 14);
                }});
  e->push_back({{"d_handle_90", "D-handle, 90 mm span, 14 mm grip", "handle",
                 Feature("grip bar 14 mm", {0, 30, 0}, kY, 14)},
                [] {
                  std::vector<Eigen::Vector2d> path = {{-45, 0}};
                  const std::vector<Eigen::Vector2d> c1 = ArcPoints({-35, 20}, 10, kPi, kPi / 2, 8);
                  const std::vector<Eigen::Vector2d> c2 = ArcPoints({35, 20}, 10, kPi / 2, 0, 8);
                  path.insert(path.end(), c1.begin(), c1.end());
                  path.insert(path.end(), c2.begin(), c2.end());
                  path.push_back({45, 0});
                  return Plate(StrokeOutline(path, 14), 12);
                }});
}

std::vector<Entry> BuildCatalogue() {
  std::vector<Entry> entries;
  AddShafts(&entries);
  AddPinsAndBolts(&entries);
  AddNutsWashersRings(&entries);
  AddTubesSpacersConnectors(&entries);
  AddProfilesAndBrackets(&entries);
  AddGearsHooksHandles(&entries);
  // Round parts lying on their side sit in the default gripper's grooves; nuts and rings lying
  // flat with a 10-18 mm bore (and the O-ring's 16 mm) are held from inside by the bore
  // gripper's blades; everything else is held by its flat sides, which the flat-pad fingertips
  // are made for. (The M12 flange nut's 12 mm bore left the blades without force closure in 8
  // of 10 grasps: flat pads.)
  // The 12-14 mm pins and the M12 bolts' shanks sit in the pin gripper's 7 mm-radius
  // grooves (the 20 mm grooves held them on a strip; the carriage bolt 7, 8, 8 grasps there
  // against 10, 10, 10 in the pin grooves, plan seeds 1-3, 22 of 30 passing; 17 of 30 since the
  // pin grooves keep three floor-noise sigmas above the floor, 29 and 30 on scene seeds 12 and 13,
  // docs/planner.md). The M12 hex bolt too, since the pin grooves are seated on contact: over
  // scene seeds 11-13 and plan seeds 1-3 they gave it 65 grasps with 56 passing, the 20 mm
  // grooves 39 with 28 (on seed 11 alone 26 with 24 against 13 with 13). Short
  // hexagons lying flat are held by the plate gripper's 5 mm pads, low enough to keep contact
  // above the floor, and bars lying flat by the bar gripper's (the same pads, 10 mm wide).
  const std::set<std::string> grooved_categories = {"shaft", "stepped_shaft", "pin", "bolt"};
  const std::set<std::string> pin_ids = {"dowel_pin_d12_l45", "clevis_pin_d14_l55",
                                         "carriage_bolt_m12_l60", "hex_bolt_m12_l50"};
  // The 20 mm square tube too, though it lies on a side 20 mm tall: over scene seeds 11-13 and
  // plan seeds 1-3 the plate pads gave it 90 grasps with 85 passing, the flat pads 85 with 72.
  const std::set<std::string> plate_ids = {"flange_nut_m12", "hex_standoff_af17_l30",
                                           "square_tube_20_l80"};
  // The bars lying flat take the same pads cut to 10 mm wide, which tilt in their own plane
  // without touching the floor and have more room along the bar. Scene
  // seeds 11 and 13, plan seeds 1-3: the flat bar 60 grasps with 59 passing against 47 with 36
  // for the plate pads, the link plate 57 with 54 against 49 with 44 (grippers/bar/gripper.yaml).
  const std::set<std::string> bar_ids = {"flat_bar_60x20x6", "link_plate_70x22x8"};
  const std::set<std::string> grooved_ids = {"hex_bar_af19_l90", "round_tube_d22_l90"};
  // The O-ring is held from inside too, its inner equator 3 mm above the floor: flat pads, the
  // grooves and the plate pads gave it no grasp, the blades 10 of 10 passing (plan seeds 1-3).
  const std::set<std::string> bore_ids = {"hex_nut_m16", "hex_nut_m12", "bearing_ring_26x18x10",
                                          "round_spacer_d20_l25", "o_ring_28x6"};
  // The spur gear's 8 mm bore takes the same blades at 2/3 the size, centred on the rim the
  // cameras see (its teeth shed plane pads: grippers/small_bore/gripper.yaml). Scene seeds 11
  // and 13-15, plan seeds 1-3: 120 grasps, all passing; no other shipped gripper gave it 10.
  const std::set<std::string> small_bore_ids = {"spur_gear_z12_m2"};
  // Washers lying flat (2-3 mm, lower than the floor margin) take blades 2 mm tall, with the
  // washers told apart from the floor by their neighbourhoods' height (grippers/washer).
  // Scene seeds 11 and 13, plan seeds 1-3: 116 grasps, all passing; no other gripper gave any.
  const std::set<std::string> washer_ids = {"flat_washer_m16", "fender_washer_m10"};
  // Profiles and the angle bracket stand on an edge or a leg: their 4-5 mm walls are held across
  // their thickness by the thin-pad stroke (2-22 mm). (The Z-bracket gave 3 passing grasps with
  // flat pads and none with thin ones.) The 16 mm square bar is held by the thin pads too: over
  // scene seeds 11-13 and plan seeds 1-3 they gave it 86 grasps with 85 passing (10 a plan but
  // 8 on two near a wall), the flat pads 90 with 72.
  const std::set<std::string> thin_ids = {"l_profile_40x30x5_w24", "u_channel_40x25x4_w22",
                                          "t_profile_30x30x5_w20", "angle_bracket_40x40x5_w20",
                                          "square_bar_16_l90"};
  // The hooks and the D-handle curve along a pad: the narrow pads' 4 mm planes stay on their
  // walls (scene seeds 11-13, plan seed 1: 88 grasps with 83 passing against 66 with 52 for
  // the flat pads; grippers/narrow_pad/gripper.yaml).
  const std::set<std::string> narrow_ids = {"j_hook_w12", "s_hook_w8_t14", "d_handle_90"};
  for (Entry& entry : entries) {
    entry.info.grasp.p_OF *= kMm;
    entry.info.grasp.width *= kMm;
    if (pin_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "pin";
    } else if (plate_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "plate";
    } else if (bar_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "bar";
    } else if (grooved_categories.count(entry.info.category) > 0 ||
               grooved_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "default";
    } else if (bore_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "bore";
    } else if (small_bore_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "small_bore";
    } else if (washer_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "washer";
    } else if (thin_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "thin_pad";
    } else if (narrow_ids.count(entry.info.id) > 0) {
      entry.info.gripper = "narrow_pad";
    } else {
      entry.info.gripper = "flat_pad";
    }
  }
  return entries;
}

const std::vector<Entry>& Catalogue() {
  static const std::vector<Entry>* const kEntries = new std::vector<Entry>(BuildCatalogue());
  return *kEntries;
}

}  // namespace

const std::vector<LibraryObjectInfo>& ListLibraryObjects() {
  static const std::vector<LibraryObjectInfo>* const kInfos = [] {
    auto* infos = new std::vector<LibraryObjectInfo>();
    for (const Entry& entry : Catalogue()) infos->push_back(entry.info);
    return infos;
  }();
  return *kInfos;
}

std::vector<std::string> ListLibraryCategories() {
  std::vector<std::string> categories;
  for (const LibraryObjectInfo& info : ListLibraryObjects()) {
    if (std::find(categories.begin(), categories.end(), info.category) == categories.end()) {
      categories.push_back(info.category);
    }
  }
  return categories;
}

absl::StatusOr<LibraryObject> MakeLibraryObject(const std::string& id) {
  for (const Entry& entry : Catalogue()) {
    if (entry.info.id != id) continue;
    absl::StatusOr<TriangleMesh> mesh_mm = entry.build();
    if (!mesh_mm.ok()) {
      return absl::InternalError(
          absl::StrCat("library object '", id, "' failed to build: ", mesh_mm.status().message()));
    }
    return LibraryObject{entry.info, ScaleMesh(*mesh_mm, kMm)};
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown library object '", id, "' (fitgrasp-sim --list-objects lists them)"));
}

}  // namespace fitgrasp
