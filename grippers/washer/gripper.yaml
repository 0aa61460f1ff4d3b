# fitgrasp washer gripper: grippers/bore's internal grip with short blades for washers lying
# flat, whose bore wall is only 2-3 mm tall and lower than the bin's floor margin. Format:
# docs/gripper-format.md. Meshes: `make_default_gripper --design washer grippers/washer`
# (tools/make_default_gripper.cc).
#
# Each blade's outer face is a convex arc of radius 4 mm about the z axis, 5.6 mm wide (x) and
# only 2 mm tall (z) at the fingertip, 2 mm thick; above it the blade is set back 0.5 mm. Width =
# distance between the two arc apexes, so a bore of diameter D is held at width D.
format_version: 1
name: washer
description: "Parallel jaw, internal grip, washers lying flat: 8-20 mm bores, 2 mm-tall blades"
units: m
grip: internal              # the blades open to grip
width:
  min: 0.008
  max: 0.020
  initial: 0.009            # ISF starts with the blades nearly closed and opens them
  reference: 0.008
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
  contact_spacing: 0.001
collision:
  contact_allowance: 0.001
planner:                    # what this fingertip design assumes; `fitgrasp plan --set` wins
  flat_part_min_height: 0.0012    # washers lower than the floor margin are parts, not floor
  side_completion: 1              # the bore's hidden wall below its rim is what the blades touch
  side_completion_min_step: 0.0015  # a 2 mm washer's edge gets a wall
  side_completion_spacing: 0.0005   # in four rows, not one
  side_completion_look_ahead: 2     # 4 cells (8 mm) reach across a 10.5 mm bore to its far rim: no wall
  floor_clearance: 0.0005         # the fingertips go down to 0.5 mm above the floor
  seed_floor_clearance: 0.0005    # and ISF starts them there
  seed_centre_steps: 3            # start the closed blades in the middle of a ring
  isf_levels: 3
  free_rotation_spin_step: 0.2793 # a bore lets the blades turn about the approach: 16° members
  seed_cone_half_angle: 0         # start upright, and keep within 5° of the bin's down axis
  reach_cone_half_angle: 0.087
  centre_on_bore_rim: 1           # centre on the rim the cameras saw
