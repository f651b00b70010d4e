# The T-shaped object in a cluttered scene: the fourth problem of thesis Fig. 7.6 / Table 7.3 ("a
# more cluttered environment with a longer narrow passage", similar to the task of the thesis's
# reference [2]). The T stands on a table at the end of a corridor of two walls, among boxes and
# a cylinder.
#
# Layout assumed (the thesis has pictures only): the table of can_on_table.yaml (top at z = 500);
# the object specs/objects/t_shape.yaml (stem 40 x 40 x 160, 200 mm crossbar along y) at
# (720, 0); a corridor 170 mm wide (walls at y = +-90, 10 mm thick, 250 tall, x 450..650) leading
# to it from the arm's side; a tall box and a cylinder on either side of the T, a low block in
# the corridor's mouth. World frame as in can_on_table.yaml.
kind: scene
name: t_shape
description: "A T-shaped object in a cluttered scene (thesis Fig. 7.6, problem 4). Object: objects/t_shape.yaml."
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
object_pose: {position: [720, 0, 501]}
obstacles:
  - {box: [3000, 3000, 20], pose: {position: [500, 0, -10]}}       # floor
  - {box: [800, 1200, 30], pose: {position: [900, 0, 485]}}        # table top, z 470..500
  - for: {i: [0, 1], j: [0, 1]}                                    # legs
    item: {box: [40, 40, 470], pose: {position: ["${520 + 760 * i}", "${-580 + 1160 * j}", 235]}}
  # The corridor, z 501..751.
  - {box: [200, 10, 250], pose: {position: [550, -90, 626]}}
  - {box: [200, 10, 250], pose: {position: [550, 90, 626]}}
  # Clutter around the T.
  - {box: [100, 100, 300], pose: {position: [740, -200, 651]}}     # tall box, right of the T
  - {cylinder: {radius: 40, length: 250}, pose: {position: [740, 190, 626]}}  # cylinder, left
  - {box: [120, 300, 40], pose: {position: [860, 0, 521]}}         # low block behind the T
  - {box: [40, 60, 60], pose: {position: [520, -40, 531]}}         # block in the corridor's mouth
