// Writes the bundled demo part data/demo/stepped_shaft.stl: a turned steel shaft with a 12 mm
// pin, a 20 mm body (the default gripper's groove size) and a 28 mm collar, 63 mm long.
//   make_demo_part OUT.stl
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_primitives.h"

int main(int argc, char** argv) {
  CLI::App app{"Write the bundled demo part (a stepped shaft) as an STL file"};
  std::string out;
  app.add_option("OUT", out, "STL file to write, e.g. data/demo/stepped_shaft.stl")->required();
  CLI11_PARSE(app, argc, argv);
  // (r, z) profile, counter-clockwise, metres; revolved about z.
  const std::vector<Eigen::Vector2d> profile = {{0.0, 0.0},     {0.006, 0.0},   {0.006, 0.015},
                                                {0.010, 0.015}, {0.010, 0.055}, {0.014, 0.055},
                                                {0.014, 0.063}, {0.0, 0.063}};
  auto mesh = fitgrasp::RevolveProfile(profile, 64);
  if (!mesh.ok()) {
    std::fprintf(stderr, "%s\n", std::string(mesh.status().message()).c_str());
    return 1;
  }
  const absl::Status saved = fitgrasp::SaveMeshStl(out, *mesh);
  if (!saved.ok()) {
    std::fprintf(stderr, "%s\n", std::string(saved.message()).c_str());
    return 1;
  }
  std::printf("wrote %s (%d triangles)\n", out.c_str(), mesh->num_triangles());
  return 0;
}
