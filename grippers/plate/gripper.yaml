# fitgrasp plate gripper: grippers/flat_pad's plane pads cut low, for plates and bars lying flat
# (6-10 mm thick), whose sides a 14 mm pad lifted clear of the floor barely touches; also for
# the 20 mm square tube lying on a side.
# Format: docs/gripper-format.md.
# Meshes: `make_default_gripper --design plate grippers/plate` (tools/make_default_gripper.cc).
#
# Each pad is a 20 mm (x) by 5 mm (z) plane at |y| = width / 2, running from the fingertip
# (2.5 mm below the grasp centre) up; the inner face above it is set back 2 mm.
# Width = distance between the two pads.
format_version: 1
name: plate
description: "Parallel jaw, 10-30 mm stroke, 20 x 5 mm low flat fingertip pads for plates"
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
planner:                    # what this fingertip design assumes; `fitgrasp plan --set` wins
  side_completion: 1        # prismatic parts: their hidden vertical sides are the grasp faces
  seed_centre_steps: 3      # start the open jaws around a small part's middle
  floor_clearance_sigmas: 3 # the pads reach down beside flat parts: stay above the floor noise
  seat_fingers: 1           # a plane pad on a round part sinks in when fitted: seat it on contact
  align_pads: 1             # turn the pads onto the faces' planes first: ISF leaves them 3-13° off
  free_rotation_max_ratio: 0.6  # a pad turns in its own plane almost freely on a wall strip
  max_floor_lift: 0.012     # ISF sinks the low pads up to 12 mm into the floor beside a flat bar
  free_translation_slide_step: 0.0052  # slides just over dedup's 5 mm, as grippers/pin
                                       # (6 mm before: link plate 9 -> 10 grasps on plan seed 3)
  free_rotation_spin_step: 0.3491  # pads on a round flange turn about the approach: 20° members
                                  # (flange nut 8, 9, 2 -> 10, 10, 7 grasps on plan seeds 1-3)
  max_squeeze_angle: 0.38   # refuse pads that would squeeze a part out of the jaw, off its surface
                            # by more than atan(0.4) = 21.8°: below a round part's equator (tool
                            # set, scene seeds 11 / 12 / 13: 302 / 324, 190 / 267, 230 / 312 ->
                            # 306 / 324, 186 / 254, 233 / 305 passing; docs/planner.md)
