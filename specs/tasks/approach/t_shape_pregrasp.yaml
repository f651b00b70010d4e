# The pre-grasp form of t_shape.yaml (the benchmark's goal until 2026-12-18): the same scene and
# start convention, with an open-hand pre-grasp as the goal instead of a grasp. Kept for the
# comparison in README.md ("Pre-grasp goals") and for tests that pin its seeds; not one of the six.
#
# Approach task (thesis ch.7, issue 4): Reach a pre-grasp of the T-shaped object in a cluttered scene (thesis Fig. 7.6, problem 4)
#
# The goal is given directly, so the plan stage runs without the solve stage: a pre-grasp with
# the hand open (the PIPs at 5 deg, 1 deg above their lower limit; thumb opposed at thumb.base 0) and the palm
# pose in the object frame (palm frame of specs/hands/sah.yaml: x out of the grasping face,
# z towards the finger bases). It was found by a sweep like tests/planner/scene_test.cpp's
# (the palm's grasping face towards the object from 60 deg above, t_shape0); the arm's IK branch
# is chosen by the planner (collision-free, nearest to the start). The start is the goal's arm
# configuration turned 25 deg to the left about axis 1, with the hand closed (fingers at 50 deg, thumb base 60):
# the straight motion to the goal sweeps the opening fingers through the scene.
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.t_shape_pregrasp
description: "Reach a pre-grasp of the T-shaped object in a cluttered scene (thesis Fig. 7.6, problem 4)"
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
    start: {arm: [21.653, 0.747, 99.461, -61.879, -20.91, 30.227], hand: {thumb.base: 60, index.mcp.flexion: 50, middle.mcp.flexion: 50, ring.mcp.flexion: 50, index.pip: 50, middle.pip: 50, ring.pip: 50, thumb.mcp.flexion: 30, thumb.pip: 30}}
    goal:
      hand: {thumb.base: 0, index.pip: 5, middle.pip: 5, ring.pip: 5, thumb.pip: 5}
      palm: {position: [-118.505, 55.897, 326.642], rpy: [90, 120, 105]}
arm: arms/tx90.yaml
scene: scenes/t_shape.yaml
