# fitgrasp pin gripper: the same LEHF20-class parallel jaw as grippers/default, with fingertips
# cut for 12-14 mm pins and bolt shanks. Format: docs/gripper-format.md.
# Meshes: `make_default_gripper --design pin grippers/pin` (tools/make_default_gripper.cc), drawn
# in the gripper frame G at width.reference.
#
# Each fingertip has a concave cylindrical groove of radius 7 mm, 2 mm deep, running along x
# over the finger's 14 mm width: a 12-14 mm pin lying across the jaws sits in both grooves at once.
# The tips end 3.5 mm below the groove axis, so they stay 2.5 mm above the floor under a 12 mm pin.
format_version: 1
name: pin
description: "Parallel jaw, 8-24 mm stroke, 7 mm-radius cylindrical groove fingertips for pins"
units: m
frame:                      # the meshes are drawn in G already
  jaw_axis: [0, 1, 0]       # finger 'positive' opens along +y
  approach_axis: [0, 0, 1]  # out of the palm, toward the part
  origin: [0, 0, 0]         # midway between the groove bottoms
width:
  min: 0.008                # d_min
  max: 0.024                # d_max
  initial: 0.014            # d0, where ISF starts
  reference: 0.014          # the width the finger meshes are drawn at
fingers:
  - name: left
    side: negative
    body: finger_negative_body.stl
    contact: finger_negative_contact.stl
  - name: right
    side: positive
    body: finger_positive_body.stl
    contact: finger_positive_contact.stl
palm:                       # gripper body between the finger roots (z = -45 mm) and the wrist
  - name: body
    box: {size: [0.050, 0.070, 0.030], xyz: [0, 0, -0.060]}
wrist:                      # adapter plate / wrist up to the robot's tool flange
  - name: adapter
    cylinder: {radius: 0.025, length: 0.040, xyz: [0, 0, -0.095]}
flange: {xyz: [0, 0, -0.115], rpy: [0, 0, 0]}   # robot tool flange T in G
sampling:
  contact_spacing: 0.0015   # contact-surface sample spacing at the finest pyramid level
collision:
  contact_allowance: 0.001  # scene points this close to a contact face are contact, not collision
planner:                    # what this fingertip design assumes; `fitgrasp plan --set` wins
  align_to_shaft_axis: 1    # turn fits onto the pin's axis as the cloud shows it, as grippers/default (docs/planner.md)
  floor_clearance_sigmas: 3 # tips 2.5 mm above the floor: keep them 3 floor-noise sigmas clear, as the pads
                            # (dowel pin: 91 of 200 fits refused, fingers on the approach -> 10 grasps in 4 runs)
  seat_fingers: 1           # stop each groove where it touches, as grippers/default: the hidden underside let fits
                            # sink 1.2-1.7 mm into the pin (seeds 1-3 x scene seeds 11-13: 198 -> 211 of 235 passing)
  seat_on_round_section: 1 # centre the grooves on the pin's circle and close them onto it, as grippers/default: its four parts,
                            # scene seeds 11/14/15/17/20/22 x plan seeds 1-2, 367 of 468 -> 405 of 470 passing (docs/planner.md)
  free_translation_slide_step: 0.0052  # slide members just over dedup's 5 mm: 31 mm of a 45 mm dowel gives 7 places
                                       # (dowel 19 -> 23 grasps, clevis 27 -> 29 of 30 passing, seeds 1-3)
