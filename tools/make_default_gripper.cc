// Generates the meshes of the shipped default gripper (grippers/default/): two fingertips with
// concave cylindrical grooves for 1-3 cm parts, modelled on the paper's SMC LEHF20-class
// electric parallel gripper. The YAML beside the meshes is written by hand; this tool only makes
// the finger bodies and their contact faces, in the gripper frame G at the reference width.
//
//   make_default_gripper [--design groove|pin|flat|plate|bar|thin|narrow|bore|small_bore|washer]
//                        OUT_DIR
//
// Geometry (metres): finger j sits on side s_j·y. Its groove is a circular arc of radius
// `radius` about the x axis through the grasp centre, cut `depth` deep into the inner
// face, so a 2·`radius` cylinder centred at the origin touches the whole groove of both
// fingers at the reference width (the distance between the two groove bottoms).
// The groove is asymmetric, as on bin-picking jaws: its upper part (toward the palm, −z) runs to
// the inner face 45.6° above the centre, its lower part stops `lower_z` below the centre and
// the fingertip ends `tip_z` below it. So a 10-30 mm round part lying on a floor can be gripped at
// its axis: the tips stay above the floor for any part thicker than 2·`tip_z` = 9 mm
// (grippers/default). Pin design (grippers/pin): the same finger cut for 12-14 mm pins, a 7 mm
// groove radius, 2 mm deep, on 14 mm-wide fingers (more distinct places along a 45 mm pin)
// whose tips end 3.5 mm below the axis, 2.5 mm above the floor under a 12 mm pin.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_primitives.h"

namespace {

// A grooved fingertip (grippers/default and grippers/pin).
struct GrooveDesign {
  double reference_width;  // Groove bottom to groove bottom.
  double radius;
  double depth;
  double lower_z;         // Lower end of the groove arc, below the centre.
  double tip_z;           // Fingertip end.
  double pad_half_width;  // Along x.
};
constexpr GrooveDesign kDefaultGroove = {0.020, 0.010, 0.003, 0.003, 0.0045, 0.010};
constexpr GrooveDesign kPinGroove = {0.014, 0.007, 0.002, 0.002, 0.0035, 0.007};
constexpr double kReferenceWidth = kDefaultGroove.reference_width;
constexpr double kBackThickness = 0.006;  // Behind the groove bottom.
constexpr double kRootZ = -0.045;         // Where the finger meets the palm.
constexpr double kTipChamfer = 0.004;     // 45° chamfer on the outer fingertip corner.
constexpr int kArcSegments = 24;
// Flat-pad design (grippers/flat_pad): a plane pad on each finger, from the fingertip up
// the pad height, the inner face above it set back kPadRelief so tall parts touch the pad only.
// Plate design (grippers/plate): the same pads 5 mm tall, ending 2.5 mm below the grasp centre,
// for plates and bars 6-10 mm thick lying flat: a 14 mm pad lifted clear of the floor beside a
// 6 mm flat bar kept 7-12 % of its face in contact, under the planner's 15 % floor.
// Bar design (grippers/bar): the plate pads and fingers cut to 10 mm wide (x), for bars lying
// flat. Tilted 20° in its own plane a 10 mm pad drops its lower corner 1.7 mm, a 20 mm one
// 3.4 mm, so on a 6 mm bar only the narrower pads' tilted grasps stay on the side above the
// floor; and along a 60 mm bar they have 50 mm of room instead of 40.
// Thin design (grippers/thin_pad): flat_pad's pads and fingers cut to 10 mm wide (x), so they
// find room along the 20-25 mm walls of profiles standing on end.
// Narrow design (grippers/narrow_pad): the thin design's pads and fingers cut to 4 mm wide (x),
// for hooks and handles whose walls curve along the pad: a 10 mm plane pad on the S-hook's 8 mm
// inner radius stands 1.8 mm off the wall at its middle, a 4 mm one 0.25 mm.
struct PadDesign {
  double tip_z;       // Fingertip end, below the grasp centre.
  double height;      // Pad height from the fingertip up.
  double half_width;  // Along x.
};
constexpr PadDesign kFlatPad = {0.006, 0.014, 0.010};
constexpr PadDesign kPlatePad = {0.0025, 0.005, 0.010};
constexpr PadDesign kBarPad = {0.0025, 0.005, 0.005};
constexpr PadDesign kThinPad = {0.006, 0.014, 0.005};
constexpr PadDesign kNarrowPad = {0.006, 0.014, 0.002};
constexpr double kPadRelief = 0.002;
constexpr double kFlatTipChamfer = 0.002;
// Bore designs (an internal grip): each finger is a thin blade whose outer face is a convex
// arc of radius reference_width / 2 about the z axis, half_chord either side of the y axis, from
// the fingertip up band_height; above the band the blade is set back so only the band touches a
// bore. The blades go into a bore closed and open against its wall. grippers/bore is made for
// 10-18 mm bores, with a 5 mm arc tighter than all of them (a 6 mm arc, conformal with a 12 mm
// bore, touched it at a corner when off the axis: the M12 flange nut passed 16 of 40 grasps on
// scene seeds 14 and 17, plan seeds 1-2, against 40 of 40 with the 5 mm arc).
// grippers/small_bore's blades are cut to 2/3 the size for the 8 mm bore of a gear lying flat
// (closed to 8 mm, the bore blades' corners stand 2.6 mm off the axis, an 8 mm bore's wall
// 1.9 mm there, so they do not go in), with a 3 mm arc, tighter than the bore: a blade off the
// axis then touches at its apex, not at a corner. grippers/washer's band is only 2 mm tall, for
// the 2-3 mm bore wall of a washer lying flat.
struct BoreDesign {
  double reference_width;   // Arc apex to arc apex: a bore of this diameter fits both.
  double half_chord;        // Along x.
  double thickness;         // Arc apex to the blade's back (toward the centre).
  double tip_z;             // Fingertip end, below the grasp centre.
  double band_height;       // Contact band, from the fingertip up.
  double relief;            // Above the band: the apex set back by this much.
  double upper_half_chord;  // The blade above the band, along x.
};
constexpr BoreDesign kBore = {0.010, 0.0035, 0.0025, 0.004, 0.008, 0.0015, 0.003};
constexpr BoreDesign kSmallBore = {0.006, 0.0023, 0.0017, 0.004, 0.008, 0.001, 0.002};
// Washers lying flat: a 2 mm band at the very tip (the bore's wall is 2-3 mm tall), a 4 mm arc
// tighter than a 10.5 mm bore, the blade above set back only 0.5 mm.
constexpr BoreDesign kWasher = {0.008, 0.0028, 0.002, 0.004, 0.002, 0.0005, 0.0025};

struct FingerGeometry {
  std::vector<Eigen::Vector2d> outline;  // (y, z), counter-clockwise.
  std::vector<Eigen::Vector2d> groove;   // (y, z) polyline along the outline's direction.
};

// Grooved finger on the +y side.
FingerGeometry PositiveFinger(const GrooveDesign& d) {
  const double bottom = 0.5 * d.reference_width;                 // Groove bottom, |y|.
  const double inner = bottom - d.depth;                         // Inner face, |y|.
  const double back = bottom + kBackThickness;                   // Back face, |y|.
  const double centre = bottom - d.radius;                       // Groove axis, y.
  const double upper = -std::acos((inner - centre) / d.radius);  // Angle of the upper lip.
  const double lower = std::asin(d.lower_z / d.radius);
  const double lower_y = centre + d.radius * std::cos(lower);
  FingerGeometry g;
  // Counter-clockwise in (y, z): root, back face, chamfered tip, up the tip's inner face to the
  // groove's lower end, the groove (z falling, toward the palm), the inner face to the root.
  g.outline = {{inner, kRootZ},
               {back, kRootZ},
               {back, d.tip_z - kTipChamfer},
               {back - kTipChamfer, d.tip_z},
               {lower_y, d.tip_z}};
  for (int i = 0; i <= kArcSegments; ++i) {
    const double a = lower + (upper - lower) * i / kArcSegments;
    const Eigen::Vector2d p(centre + d.radius * std::cos(a), d.radius * std::sin(a));
    g.groove.push_back(p);
    g.outline.push_back(p);
  }
  return g;
}

// Finger on the +y side of a flat-pad design: the pad is the plane |y| = reference / 2.
FingerGeometry PositiveFlatFinger(const PadDesign& d) {
  const double inner = 0.5 * kReferenceWidth;
  const double back = inner + kBackThickness;
  const double pad_top = d.tip_z - d.height;
  FingerGeometry g;
  // Counter-clockwise in (y, z): root (set back), back face, chamfered tip, the pad (z falling,
  // toward the palm), a 45° relief to the set-back inner face.
  g.outline = {{inner + kPadRelief, kRootZ},
               {back, kRootZ},
               {back, d.tip_z - kFlatTipChamfer},
               {back - kFlatTipChamfer, d.tip_z},
               {inner, d.tip_z},
               {inner, pad_top},
               {inner + kPadRelief, pad_top - kPadRelief}};
  g.groove = {{inner, d.tip_z}, {inner, pad_top}};
  return g;
}

// Mirror y -> -y; reversing the order keeps the outline counter-clockwise.
FingerGeometry Mirror(const FingerGeometry& g) {
  FingerGeometry m;
  for (auto it = g.outline.rbegin(); it != g.outline.rend(); ++it)
    m.outline.emplace_back(-it->x(), it->y());
  for (auto it = g.groove.rbegin(); it != g.groove.rend(); ++it)
    m.groove.emplace_back(-it->x(), it->y());
  return m;
}

// Writes a finger's body and contact meshes as DIR/finger_SIDE_{body,contact}.stl; 0 or 1.
int WriteFingerMeshes(const std::filesystem::path& dir, const std::string& side,
                      const fitgrasp::TriangleMesh& body, const fitgrasp::TriangleMesh& contact) {
  for (const auto& [name, mesh] : {std::pair{"body", &body}, std::pair{"contact", &contact}}) {
    const std::string path = (dir / ("finger_" + side + "_" + name + ".stl")).string();
    const absl::Status status = fitgrasp::SaveMeshStl(path, *mesh);
    if (!status.ok()) {
      std::fprintf(stderr, "%s\n", std::string(status.message()).c_str());
      return 1;
    }
    std::printf("wrote %s (%d triangles)\n", path.c_str(), mesh->num_triangles());
  }
  return 0;
}

// Extrudes the finger's outline and contact line over |x| <= half_width.
int Write(const std::filesystem::path& dir, const std::string& side, const FingerGeometry& g,
          double half_width) {
  // (u, v, w) = (y, z, x): y × z = x.
  const Eigen::Vector3d u = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d v = Eigen::Vector3d::UnitZ();
  auto body = fitgrasp::ExtrudePolygon(g.outline, -half_width, half_width, u, v);
  if (!body.ok()) {
    std::fprintf(stderr, "finger %s: %s\n", side.c_str(),
                 std::string(body.status().message()).c_str());
    return 1;
  }
  const fitgrasp::TriangleMesh contact =
      fitgrasp::ExtrudePolyline(g.groove, -half_width, half_width, u, v);
  return WriteFingerMeshes(dir, side, *body, contact);
}

// The bore design's +y finger: cross-sections in the (x, y) plane, extruded along z.
struct BladeGeometry {
  std::vector<Eigen::Vector2d> band;   // (x, y) outline of the contact band, counter-clockwise.
  std::vector<Eigen::Vector2d> upper;  // (x, y) outline of the set-back blade above it.
  std::vector<Eigen::Vector2d> arc;    // (x, y) contact arc, walked counter-clockwise.
};

BladeGeometry PositiveBlade(const BoreDesign& d) {
  const double radius = 0.5 * d.reference_width;
  const double back = radius - d.thickness;
  BladeGeometry g;
  g.band = {{-d.half_chord, back}, {d.half_chord, back}};
  for (int i = 0; i <= kArcSegments; ++i) {
    const double x = d.half_chord - 2.0 * d.half_chord * i / kArcSegments;
    g.arc.emplace_back(x, std::sqrt(radius * radius - x * x));
  }
  g.band.insert(g.band.end(), g.arc.begin(), g.arc.end());
  const double top = radius - d.relief;
  g.upper = {{-d.upper_half_chord, back},
             {d.upper_half_chord, back},
             {d.upper_half_chord, top},
             {-d.upper_half_chord, top}};
  return g;
}

// Mirror y -> -y in the (x, y) plane, keeping the walk counter-clockwise.
std::vector<Eigen::Vector2d> MirrorY(const std::vector<Eigen::Vector2d>& path) {
  std::vector<Eigen::Vector2d> m;
  for (auto it = path.rbegin(); it != path.rend(); ++it) m.emplace_back(it->x(), -it->y());
  return m;
}

int WriteBlade(const std::filesystem::path& dir, const std::string& side, const BoreDesign& d,
               const BladeGeometry& g) {
  // (u, v, w) = (x, y, z).
  const double band_top = d.tip_z - d.band_height;
  auto band = fitgrasp::ExtrudePolygon(g.band, band_top, d.tip_z);
  auto upper = fitgrasp::ExtrudePolygon(g.upper, kRootZ, band_top);
  if (!band.ok() || !upper.ok()) {
    std::fprintf(stderr, "finger %s: %s\n", side.c_str(),
                 std::string((band.ok() ? upper.status() : band.status()).message()).c_str());
    return 1;
  }
  fitgrasp::TriangleMesh body = *band;
  fitgrasp::AppendMesh(*upper, &body);
  const fitgrasp::TriangleMesh contact = fitgrasp::ExtrudePolyline(g.arc, band_top, d.tip_z);
  return WriteFingerMeshes(dir, side, body, contact);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write the finger meshes of a shipped gripper design into OUT_DIR"};
  std::string design = "groove";
  std::string out;
  app.add_option("--design", design,
                 "groove (grippers/default), pin, flat (flat_pad), plate, bar, thin (thin_pad), "
                 "narrow (narrow_pad), bore, small_bore or washer")
      ->check(CLI::IsMember({"groove", "pin", "flat", "plate", "bar", "thin", "narrow", "bore",
                             "small_bore", "washer"}))
      ->capture_default_str();
  app.add_option("OUT_DIR", out, "Folder the four finger STL files are written to")->required();
  CLI11_PARSE(app, argc, argv);
  const std::map<std::string, PadDesign> pads = {{"flat", kFlatPad},
                                                 {"plate", kPlatePad},
                                                 {"bar", kBarPad},
                                                 {"thin", kThinPad},
                                                 {"narrow", kNarrowPad}};
  const auto pad = pads.find(design);
  const bool flat = pad != pads.end();
  const std::filesystem::path dir(out);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    std::fprintf(stderr, "cannot create %s: %s\n", out.c_str(), error.message().c_str());
    return 1;
  }
  const std::map<std::string, BoreDesign> bores = {
      {"bore", kBore}, {"small_bore", kSmallBore}, {"washer", kWasher}};
  const auto bore = bores.find(design);
  if (bore != bores.end()) {
    const BladeGeometry positive = PositiveBlade(bore->second);
    const BladeGeometry negative{MirrorY(positive.band), MirrorY(positive.upper),
                                 MirrorY(positive.arc)};
    return WriteBlade(dir, "negative", bore->second, negative) |
           WriteBlade(dir, "positive", bore->second, positive);
  }
  const GrooveDesign& design_groove = design == "pin" ? kPinGroove : kDefaultGroove;
  const FingerGeometry positive =
      flat ? PositiveFlatFinger(pad->second) : PositiveFinger(design_groove);
  const double half_width = flat ? pad->second.half_width : design_groove.pad_half_width;
  return Write(dir, "negative", Mirror(positive), half_width) |
         Write(dir, "positive", positive, half_width);
}
