# Approach task (thesis ch.7, issue 4): the narrow-passage variant of problem 4 (specs/scenes/
# t_shape_cell.yaml), pre-grasp 3 of 3. Not one of the six benchmark tasks; run it with
# `./tg plan-bench --tasks t_shape_cell_1,t_shape_cell_2,t_shape_cell_3`.
#
# How the three pre-grasps were found: specs/scenes/t_shape_cell.yaml. This one moves the palm
# 60 deg downwards along the base's line of sight, towards the crossbar's point (0, 0, 180).
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.t_shape_cell_3
description: "Reach a pre-grasp of the T-shaped object at the mouth of a narrow cell (variant of thesis Fig. 7.6, problem 4), pre-grasp 3 of 3"
units: {length: mm, angle: deg}   # the plan block: joint angles in degrees, the palm in millimetres
hand: hands/sah.yaml
object: objects/t_shape.yaml
contacts:
  - {hand: thumb.tip, object: stem.front}
stages:
  plan:
    strategy: linear
    seed: 1
    max_time: 10
    samples: 100000          # N of Algorithm 7.4 (Table 7.1 starts at 1000; meant never to bind before max_time)
    start: {arm: [-36.975, -12.561, 75.730, 107.074, 77.489, -87.978], hand: {thumb.base: 20, index.pip: 10, middle.pip: 10, ring.pip: 10, thumb.pip: 10}}
    goal:
      hand: {thumb.base: 0, index.pip: 5, middle.pip: 5, ring.pip: 5, thumb.pip: 5}
      palm: {position: [-141.237, -70.7107, 283.209], rpy: [-45, 60, 0]}
arm: arms/tx90.yaml
scene: scenes/t_shape_cell.yaml
