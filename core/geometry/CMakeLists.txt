# fitgrasp_geometry: clouds, meshes, their I/O, sampling, normals and nearest-neighbour index.
# PCL is used only inside the .cc files here: the headers expose Eigen types, so code that links
# this library does not compile PCL headers.
fitgrasp_add_library(fitgrasp_geometry
  SOURCES
    circle_fit.cc
    cloud_io.cc
    cloud_validation.cc
    mesh_io.cc
    mesh_primitives.cc
    mesh_sampling.cc
    nearest_neighbor_index.cc
    normal_estimation.cc
    plane_segmentation.cc
    point_cloud.cc
    triangle_mesh.cc
    voxel_filter.cc
  PUBLIC_DEPS Eigen3::Eigen absl::status absl::statusor absl::strings
  PRIVATE_DEPS ${PCL_LIBRARIES} nanoflann::nanoflann absl::flat_hash_map)
target_include_directories(fitgrasp_geometry SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(fitgrasp_geometry PRIVATE ${PCL_DEFINITIONS})
target_precompile_headers(fitgrasp_geometry PRIVATE
  <pcl/point_types.h> <pcl/point_cloud.h> <pcl/conversions.h>)
