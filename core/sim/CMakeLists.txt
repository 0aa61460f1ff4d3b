# fitgrasp_sim: bin simulator (objects, bins, drop-and-settle, depth cameras, ground truth).
# FCL, OpenCV and PCL (through fitgrasp_geometry) are used only inside the .cc files: the headers
# expose Eigen and our own types.
fitgrasp_add_library(fitgrasp_sim
  SOURCES
    bin_model.cc
    camera_rig.cc
    cloud_fusion.cc
    depth_png.cc
    depth_preview.cc
    depth_renderer.cc
    depth_sensor.cc
    object_library.cc
    object_model.cc
    object_placer.cc
    part_builders.cc
    scene_description.cc
    scene_generator.cc
    scene_writer.cc
  PUBLIC_DEPS fitgrasp_geometry fitgrasp_common
  PRIVATE_DEPS nlohmann_json::nlohmann_json fcl fitgrasp_image opencv_core opencv_imgproc)
