# fitgrasp_sim: bin simulator (objects, bins, cameras, ground truth).
fitgrasp_add_library(fitgrasp_sim
  SOURCES scene_description.cc
  PUBLIC_DEPS fitgrasp_geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
