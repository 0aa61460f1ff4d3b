# fitgrasp narrow-pad gripper: thin_pad's fingers and 2-22 mm stroke with plane pads only 4 mm
# wide, for hooks and handles: their walls curve along a pad, and a wide plane pad meets a curved
# wall at its edges or its middle only. Format: docs/gripper-format.md.
# Meshes: `make_default_gripper --design narrow`, drawn at width 20 mm.
#
# Each pad is a 4 mm (x) by 14 mm (z) plane at |y| = width / 2, running from the fingertip up;
# the inner face above it is set back 2 mm. Width = distance between the two pads. On the
# S-hook's 8 mm inner radius a 10 mm pad (thin_pad) stands 1.8 mm off the wall at its middle, a
# 4 mm one 0.25 mm. Scene seeds 11 / 12 / 13, plan seed 1, grasps (passing), flat_pad ->
# narrow_pad: J-hook 10 (10), 5 (5), 6 (4) -> 10 (10), 10 (10), 10 (10); S-hook 1 (0), 6 (2),
# 10 (7) -> 10 (8), 8 (5), 10 (10); D-handle 10 (9), 10 (10), 8 (5) -> 10 (10) on each
# (docs/planner.md).
format_version: 1
name: narrow_pad
description: "Parallel jaw, 2-22 mm stroke, 4 x 14 mm narrow flat fingertip pads for hooks and handles"
units: m
width:
  min: 0.002
  max: 0.022
  initial: 0.021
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
planner:                    # what this fingertip design assumes; `fitgrasp plan --set` wins
  side_completion: 1        # prismatic parts: their hidden vertical sides are the grasp faces
  seed_centre_steps: 3      # start the open jaws around a small part's middle
  floor_clearance_sigmas: 3 # the pads reach down beside flat parts: stay above the floor noise
  seat_fingers: 1           # a plane pad on a round part sinks in when fitted: seat it on contact
  align_pads: 1             # turn the pads onto the faces' planes first: ISF leaves them 3-13° off
  free_rotation_max_ratio: 0.6  # a pad turns in its own plane almost freely on a wall strip
  free_translation_slide_step: 0.006  # slide a pad fit along its wall to its other places,
  free_translation_max_rms_growth: 3   # as thin_pad does
  free_translation_min_coverage: 0.5
  max_point_to_plane_rms: 0.0005  # S-hook, scene seeds 11 / 12 / 13: 0.4 mm 10 (7), 2 (2), 7 (7);
                                  # 0.5 mm 10 (8), 8 (5), 10 (10); 0.7 mm 10 (7), 9 (5), 10 (9)
