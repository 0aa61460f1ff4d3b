# fitgrasp bar gripper: grippers/plate's low pads cut to 10 mm wide, for bars lying flat (6-10 mm
# thick). Tilted 20° in its own plane (a free-rotation family member) a 10 mm pad drops its lower
# corner 1.7 mm, a 20 mm one 3.4 mm: on a 6 mm bar only the narrower pads' tilted grasps stay on
# its side above the floor. Along a 60 mm bar they also have 50 mm of room instead of 40 (grasps
# closer than 5 mm are one). Flat bar 60 x 20 x 6, scene seeds 11 / 13, plan seeds 1-3: 10 grasps
# on each of the six plans, 59 of 60 passing fitgrasp-eval; the plate pads 8, 9, 6 and 8, 9, 7
# grasps, 36 of 47 passing, none tilted (docs/planner.md).
# Format: docs/gripper-format.md.
# Meshes: `make_default_gripper --design bar grippers/bar` (tools/make_default_gripper.cc).
#
# Each pad is a 10 mm (x) by 5 mm (z) plane at |y| = width / 2, running from the fingertip
# (2.5 mm below the grasp centre) up; the inner face above it is set back 2 mm.
# Width = distance between the two pads.
format_version: 1
name: bar
description: "Parallel jaw, 10-30 mm stroke, 10 x 5 mm low flat fingertip pads for bars"
units: m
width:
  min: 0.010
  max: 0.030
  initial: 0.029
  reference: 0.020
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
planner:                    # grippers/plate's planner section; `fitgrasp plan --set` wins
  side_completion: 1        # prismatic parts: their hidden vertical sides are the grasp faces
  seed_centre_steps: 3      # start the open jaws around a small part's middle
  floor_clearance_sigmas: 3 # the pads reach down beside flat parts: stay above the floor noise
  seat_fingers: 1           # a plane pad sinks into a noisy wall when fitted: seat it on contact
  align_pads: 1             # turn the pads onto the faces' planes first: ISF leaves them 3-13° off
  free_rotation_max_ratio: 0.6  # a pad turns in its own plane almost freely on a wall strip
  max_floor_lift: 0.012     # ISF sinks the low pads into the floor beside a flat bar
  free_translation_slide_step: 0.0052  # slides just over dedup's 5 mm, as grippers/plate
  free_rotation_spin_step: 0.3491  # 20° members about the approach, as grippers/plate
  max_squeeze_angle: 0.38   # refuse pads that would squeeze a part out of the jaw, as grippers/plate
  side_completion_max_depth: 0.006  # walls as deep as a flat bar: deeper ones let the low pads
                            # hold a tall part's hidden side at mid-height (V-pulley lying flat,
                            # its groove under the rim: 10 grasps, 0 passing -> 10, 9; scene seed 11)
