# fitgrasp bore gripper: the same LEHF20-class parallel jaw as grippers/default, with two thin
# blades that go into a bore closed and open against its wall (an internal grip), for nuts
# and rings lying flat (an O-ring too). Format: docs/gripper-format.md.
# Meshes: `make_default_gripper --design bore grippers/bore` (tools/make_default_gripper.cc).
#
# Each blade's outer face is a convex arc of radius 5 mm about the z axis, 7 mm wide (x) and
# 8 mm tall (z) from the fingertip up; above it the blade is set back 1.5 mm. Width = distance
# between the two arc apexes, so a bore of diameter D is held at width D. The arc is tighter
# than every bore it is made for (10-18 mm), so a blade off the axis touches at its apex: a 6 mm
# arc touched a 12 mm bore at a corner (docs/planner.md, thirty-fourth Measured entry).
format_version: 1
name: bore
description: "Parallel jaw, internal grip, 8-20 mm bores, 5 mm-radius convex blades"
units: m
grip: internal              # the blades open to grip
width:
  min: 0.008
  max: 0.020
  initial: 0.009            # ISF starts with the blades nearly closed and opens them
  reference: 0.010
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
  side_completion: 1        # the bore's hidden wall below its rim is the grasp face
  seed_centre_steps: 3      # start the closed blades in the middle of a ring
  isf_levels: 3             # on a 4th, coarser level the blades lost a 6 mm O-ring's bore (196 of 200 runs)
                            # floor clearance 1.5 mm, not 3 sigma = 2.7 mm: the band reaches the O-ring's
                            # inner equator 3 mm up (0 -> 30 of 30 passing, plan seeds 1-3; docs/planner.md)
  free_rotation_spin_step: 0.2793  # a bore lets the blades turn about the approach: 16° members
                                  # (18° left the M12 nut at 9 grasps on plan seed 1: two spins failed)
  seed_cone_half_angle: 0         # start upright: the blades' tilt in a bore is barely constrained
  reach_cone_half_angle: 0.087    # and keep them within 5° of the bin's down axis (ground truth
                                  # failed blades tilted 15° across a 10 mm ring)
  approach_margin: 0.0005   # blades enter a bore closed: a 12 mm bore leaves them 1.6-2 mm, so the 3 mm
                            # margin ranked every grasp in one after all clear ones in a tool set
                            # (1 mm -> 0.5 mm: 4033 -> 4039 of 4427 passing, docs/planner.md)
  bore_rim_search: 0.005    # the 5 mm arcs fit an 18 mm bore at a chord as well as at its diameter:
                            # within 2.5 mm no rim was found on scene seed 14's bearing ring (0 grasps)
  centre_on_bore_rim: 1     # centre on the rim the cameras saw, as small_bore and washer: on scene seed 17
                            # the bearing ring's blades stood 18.7 mm open in its 18 mm bore and 9 of 10
                            # spun members pressed one blade 0.9-1.6 mm into the wall (tool set, scene seeds
                            # 11/14/15/17 x plan seeds 1-3: 3966 -> 3985 of 4427 passing; docs/planner.md)
