# fitgrasp_planning: baseline-ISF planning (explorers, guided sampling, collision, ranking).
fitgrasp_add_library(fitgrasp_planning
  SOURCES
    baseline_explorer.cc
    bin_collision.cc
    bin_model.cc
    explorer.cc
    finger_seating.cc
    flat_parts.cc
    grasp_collision_checker.cc
    grasp_planner.cc
    hidden_half.cc
    planner_overrides.cc
    kmeans.cc
    mesh_volume.cc
    pad_alignment.cc
    planning_scene.cc
    round_seating.cc
    side_completion.cc
    surface_under_pads.cc
    tool_set_planner.cc
  PUBLIC_DEPS fitgrasp_fitting fitgrasp_collision fitgrasp_common)
