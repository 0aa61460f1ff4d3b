# fitgrasp_render: pictures of clouds and grasps (OpenCV), for people.
fitgrasp_add_library(fitgrasp_render
  SOURCES grasp_render.cc label_layout.cc
  PUBLIC_DEPS fitgrasp_planning
  PRIVATE_DEPS fitgrasp_image opencv_core opencv_imgproc)
