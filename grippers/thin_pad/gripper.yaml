# fitgrasp thin-pad gripper: plane pads on narrow fingers mounted 8 mm closer than flat_pad's, so
# a 20 mm stroke spans 2-22 mm: for the thin walls of profiles and brackets (4-5 mm legs), held
# across their thickness, and the 16 mm square bar. Format: docs/gripper-format.md.
# Meshes: `make_default_gripper --design thin`, drawn at width 20 mm.
#
# Each pad is a 10 mm (x) by 14 mm (z) plane at |y| = width / 2, running from the fingertip up;
# the inner face above it is set back 2 mm. Width = distance between the two pads. 10 mm, not
# flat_pad's 20 mm: a 20 mm pad fits a U-channel's 21 mm inner leg at one place only and crosses
# a T-profile's stem from its flange (profiles, plan seeds 1-3: 34 grasps, 30 passing -> 56, 55;
# docs/planner.md).
format_version: 1
name: thin_pad
description: "Parallel jaw, 2-22 mm stroke, 10 x 14 mm flat fingertip pads for thin walls"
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
  free_translation_slide_step: 0.006  # slide a pad fit along its wall to the wall's other places,
  free_translation_max_rms_growth: 3   # keeping copies whose RMS grew up to 3x (not 1.2x) and which
  free_translation_min_coverage: 0.5   # keep half the fit's coverage: thin-pad parts, scene seed 11,
                                       # plan seeds 1-3: 85 of 86 grasps passing -> 106 of 106
  max_point_to_plane_rms: 0.0004  # 4-5 mm walls: passing fits 0.19-0.35 mm, failing 0.49-0.63
