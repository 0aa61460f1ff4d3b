# fitgrasp small-bore gripper: grippers/bore's internal grip with its blades cut to 2/3 the size,
# for the 8 mm bore of a gear lying flat (the 12 mm blades do not go in). Format:
# docs/gripper-format.md. Meshes: `make_default_gripper --design small_bore grippers/small_bore`
# (tools/make_default_gripper.cc).
#
# Each blade's outer face is a convex arc of radius 3 mm about the z axis, 4.6 mm wide (x) and
# 8 mm tall (z) from the fingertip up, 1.7 mm thick; above it the blade is set back 1 mm. The arc
# is tighter than the 8 mm bore, so a blade standing off the axis still touches at its apex (4 mm
# arcs touched at a corner: 54 of 59 grasps passed, against 59 of 59). Width = distance between
# the two arc apexes, so a bore of diameter D is held at width D.
format_version: 1
name: small_bore
description: "Parallel jaw, internal grip, 5-10 mm bores, 3 mm-radius convex blades"
units: m
grip: internal              # the blades open to grip
width:
  min: 0.005
  max: 0.010
  initial: 0.0055           # ISF starts with the blades nearly closed and opens them
  reference: 0.006
fingers:
  - name: left
    side: negative
    body: finger_negative_body.stl
    contact: finger_negative_contact.stl
  - name: right
    side: positive
    body: finger_positive_body.stl
    contact: finger_positive_contact.stl
palm:
  - name: body
    box: {size: [0.050, 0.070, 0.030], xyz: [0, 0, -0.060]}
wrist:
  - name: adapter
    cylinder: {radius: 0.025, length: 0.040, xyz: [0, 0, -0.095]}
flange: {xyz: [0, 0, -0.115], rpy: [0, 0, 0]}
sampling:
  contact_spacing: 0.0015
collision:
  contact_allowance: 0.001
planner:                    # what this fingertip design assumes; `fitgrasp plan --set` wins
  side_completion: 1        # the bore's hidden wall below its rim is what the blades touch (as grippers/bore)
  side_completion_look_ahead: 2  # 4 cells (8 mm) reach across the 8 mm bore to its far rim, seen at the
                            # same height: no wall (spur gear lying flat, scene seeds 11 and 13-15, plan
                            # seeds 1-3: 82 grasps, 7 of 12 plans short of 10 -> 120, all passing)
  seed_centre_steps: 3      # start the closed blades in the middle of a ring
  isf_levels: 3
  free_rotation_spin_step: 0.2793  # a bore lets the blades turn about the approach: 16° members
  seed_cone_half_angle: 0         # start upright, and keep within 5° of the bin's down axis
  reach_cone_half_angle: 0.087
  centre_on_bore_rim: 1     # centre on the rim the cameras saw: fits on the virtual wall of an 8 mm
                            # bore stood 0.5-1.0 mm off its axis, and the spur gear's grasps passed
                            # 6 of 51 (scene seeds 11 and 13, plan seeds 1-3; 59 of 59 on the rim)
