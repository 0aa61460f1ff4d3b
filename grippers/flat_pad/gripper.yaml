# fitgrasp flat-pad gripper: the same LEHF20-class parallel jaw as grippers/default, with plane
# fingertip pads for prismatic parts (nuts, bars, profiles, plates) whose vertical sides the
# default gripper's grooves only touch at their lips. Format: docs/gripper-format.md.
# Meshes: `make_default_gripper --design flat grippers/flat_pad` (tools/make_default_gripper.cc).
#
# Each pad is a 20 mm (x) by 14 mm (z) plane at |y| = width / 2, running from the fingertip up;
# the inner face above it is set back 2 mm. Width = distance between the two pads.
format_version: 1
name: flat_pad
description: "Parallel jaw, 10-30 mm stroke, 20 x 14 mm flat fingertip pads"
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
  free_translation_slide_step: 0 # slid pads: no part gained 10 grasps, fewer passed (docs/planner.md)
