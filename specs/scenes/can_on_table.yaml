# Grasping a can on a table: the benchmark of thesis sec. 7.4.1 (Table 7.2, Fig. 7.4-7.5).
#
# The thesis shows the scene only in pictures (the TX90 with the SA hand beside a table, a can
# on it) and gives no dimensions; the layout below is our assumption, chosen so that the can is
# comfortably inside the TX90's reach (1000 mm to the flange) at about shoulder height, and so
# that the rectilinear approach is free for the arm: the hand's fingers are what must avoid the
# table.
#
# World frame: z up, the floor at z = 0, the arm's base frame at the origin (the robot stands on
# the floor, facing +x). Table: top surface at z = 500, 800 x 1200 mm, its near edge 500 mm in
# front of the arm's axis 1. Object: specs/objects/can.yaml (66 mm across, 122 mm tall, origin at
# the centre of its bottom), standing 700 mm in front of the arm, 1 mm above the table top (a
# clearance, so that the object does not touch the table in the collision model).
kind: scene
name: can_on_table
description: "A can on a table (thesis Table 7.2). Object: objects/can.yaml."
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
object_pose: {position: [700, 0, 501]}
obstacles:
  - {box: [3000, 3000, 20], pose: {position: [500, 0, -10]}}       # floor, top at z = 0
  - {box: [800, 1200, 30], pose: {position: [900, 0, 485]}}        # table top, z 470..500
  - for: {i: [0, 1], j: [0, 1]}                                    # legs, 40 x 40, z 0..470
    item: {box: [40, 40, 470], pose: {position: ["${520 + 760 * i}", "${-580 + 1160 * j}", 235]}}
