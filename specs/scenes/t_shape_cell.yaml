# A narrow-passage variant of the fourth problem of thesis Fig. 7.6 / Table 7.3 ("a more
# cluttered environment with a longer narrow passage"; "the narrow passage was more aligned
# with the direction connecting x_ini and x_goal"). Not one of the six benchmark scenes: the
# tasks t_shape_cell_{1,2,3} use it to show how the planners compare when the approach runs
# through a passage (specs/tasks/approach/README.md, "A narrow-passage variant"). In t_shape.yaml
# the straight approach is blocked but a path 3 samples away is free.
#
# Layout assumed (the thesis has pictures only): the table of can_on_table.yaml (top at
# z = 500); the object specs/objects/t_shape.yaml at (720, 0), at the mouth of a cell open
# towards the arm: 10 mm walls, 320 mm wide inside (y -160..160), 300 mm tall (z 501..801),
# x 660..900, with a roof and a back wall. World frame as in can_on_table.yaml.
#
# The three tasks are every pre-grasp of one sweep that passes three tests. The sweep poses the
# palm as tests/planner/scene_test.cpp does: grasping face (+x) towards a point of the object
# ((0, 0, 100) and (0, 0, 180) of its frame), from elevations 0-60 deg by 15, azimuths +-40 deg
# by 10 about the base's line of sight, the palm point (s, 0, 100) on that line for s = 80 to
# 160 mm by 20, roll by 45 deg; hand open (PIPs at 5 deg, 1 above their lower limit; thumb base 0). The
# tests:
#  - the goal is collision-free on the arm's IK branch 0 (shoulder, elbow and wrist not flipped);
#  - the start, made as cans_on_shelf.yaml's (the same palm pose 400 mm back along the palm's
#    -x, on the same branch, hand nearly open), is collision-free;
#  - the straight start-goal motion collides.
# Of the 6 poses with a free goal and start on branch 0, these 3 pass the last test, in sweep
# order.
kind: scene
name: t_shape_cell
description: "The T-shaped object at the mouth of a narrow cell (a narrow-passage variant of thesis Fig. 7.6, problem 4). Object: objects/t_shape.yaml."
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
object_pose: {position: [720, 0, 501]}
obstacles:
  - {box: [3000, 3000, 20], pose: {position: [500, 0, -10]}}       # floor
  - {box: [800, 1200, 30], pose: {position: [900, 0, 485]}}        # table top, z 470..500
  - for: {i: [0, 1], j: [0, 1]}                                    # legs
    item: {box: [40, 40, 470], pose: {position: ["${520 + 760 * i}", "${-580 + 1160 * j}", 235]}}
  # The cell.
  - {box: [240, 10, 300], pose: {position: [780, -165, 651]}}      # side walls
  - {box: [240, 10, 300], pose: {position: [780, 165, 651]}}
  - {box: [240, 340, 10], pose: {position: [780, 0, 806]}}         # roof, z 801..811
  - {box: [10, 340, 310], pose: {position: [905, 0, 656]}}         # back wall
