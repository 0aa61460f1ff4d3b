# fitgrasp_fitting: iterative surface fitting (Alg. 1), its correspondence filter and IPFO.
fitgrasp_add_library(fitgrasp_fitting
  SOURCES bore_centre.cc correspondence_matcher.cc free_rotation.cc free_translation.cc ipfo.cc isf.cc
    scene_pyramid.cc shaft_axis.cc squeeze_angle.cc
  PUBLIC_DEPS fitgrasp_geometry fitgrasp_gripper)
