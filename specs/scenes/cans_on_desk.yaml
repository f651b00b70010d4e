# Cans on a desk: the first problem of thesis Fig. 7.6 / Table 7.3 ("a narrower passage" than
# the can on a table). The target can stands among four others; the gaps the fingers must pass
# through are 64 mm (the cans beside it) and 57 mm (diagonally behind).
#
# Layout assumed (the thesis has pictures only): the desk of can_on_table.yaml (top at z = 500),
# the target can (specs/objects/can.yaml) at (700, 0), the others modelled as obstacles of the
# can's size (cylinder r 33, 122 tall; the can's rounded edges are ignored, so they are slightly
# bigger than the object). World frame as in can_on_table.yaml.
kind: scene
name: cans_on_desk
description: "Cans on a desk (thesis Fig. 7.6, problem 1). Object: objects/can.yaml."
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
object_pose: {position: [700, 0, 501]}
obstacles:
  - {box: [3000, 3000, 20], pose: {position: [500, 0, -10]}}       # floor
  - {box: [800, 1200, 30], pose: {position: [900, 0, 485]}}        # desk top, z 470..500
  - for: {i: [0, 1], j: [0, 1]}                                    # legs
    item: {box: [40, 40, 470], pose: {position: ["${520 + 760 * i}", "${-580 + 1160 * j}", 235]}}
  # The other cans: beside the target (130 mm centre to centre) and behind it.
  - {cylinder: {radius: 33, length: 122}, pose: {position: [700, -130, 562]}}
  - {cylinder: {radius: 33, length: 122}, pose: {position: [700, 130, 562]}}
  - {cylinder: {radius: 33, length: 122}, pose: {position: [810, -75, 562]}}
  - {cylinder: {radius: 33, length: 122}, pose: {position: [810, 75, 562]}}
