# A can in an open box: the second problem of thesis Fig. 7.6 / Table 7.3 ("a goal configuration
# closer to the obstacles"). The hand has to come down into a box whose walls are nearly as tall
# as the can, leaving 67 mm between the can and each wall.
#
# Layout assumed (the thesis has pictures only): the table of can_on_table.yaml (top at
# z = 500); on it, centred on the can, a box with 10 mm walls, 200 x 200 mm inside and 110 mm
# tall (z 501..611; its bottom is part of the table top). Object: specs/objects/can.yaml at
# (700, 0). World frame as in can_on_table.yaml.
kind: scene
name: can_in_box
description: "A can in an open box (thesis Fig. 7.6, problem 2). Object: objects/can.yaml."
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
object_pose: {position: [700, 0, 501]}
obstacles:
  - {box: [3000, 3000, 20], pose: {position: [500, 0, -10]}}       # floor
  - {box: [800, 1200, 30], pose: {position: [900, 0, 485]}}        # table top, z 470..500
  - for: {i: [0, 1], j: [0, 1]}                                    # legs
    item: {box: [40, 40, 470], pose: {position: ["${520 + 760 * i}", "${-580 + 1160 * j}", 235]}}
  # The box's walls, z 501..611.
  - {box: [10, 220, 110], pose: {position: [595, 0, 556]}}         # near wall (towards the arm)
  - {box: [10, 220, 110], pose: {position: [805, 0, 556]}}         # far wall
  - {box: [200, 10, 110], pose: {position: [700, -105, 556]}}
  - {box: [200, 10, 110], pose: {position: [700, 105, 556]}}
