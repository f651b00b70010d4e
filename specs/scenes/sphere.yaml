# The SPHERE-strategy example of thesis sec. 7.4.2 (Table 7.4, Fig. 7.8): the hand moves among
# obstacles from an unconstrained configuration to a preshape for grasping a can, with the wrist
# orientation constraint (the palm keeps facing the can).
#
# Layout assumed (the thesis has pictures only): the table of can_on_table.yaml (top at
# z = 500); the can (specs/objects/can.yaml) at (650, -150); two posts on the table (cylinders
# r 30, 400 tall) and a bar across above them at z 800..840 that the arm has to pass around or
# under. World frame as in can_on_table.yaml.
kind: scene
name: sphere
description: "A can among posts, for the SPHERE strategy (thesis Table 7.4). Object: objects/can.yaml."
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
object_pose: {position: [650, -150, 501]}
obstacles:
  - {box: [3000, 3000, 20], pose: {position: [500, 0, -10]}}       # floor
  - {box: [800, 1200, 30], pose: {position: [900, 0, 485]}}        # table top, z 470..500
  - for: {i: [0, 1], j: [0, 1]}                                    # legs
    item: {box: [40, 40, 470], pose: {position: ["${520 + 760 * i}", "${-580 + 1160 * j}", 235]}}
  - {cylinder: {radius: 30, length: 400}, pose: {position: [560, 10, 701]}}     # posts, z 501..901
  - {cylinder: {radius: 30, length: 400}, pose: {position: [600, -320, 701]}}
  - {box: [40, 420, 40], pose: {position: [580, -155, 820]}}                   # bar between them
