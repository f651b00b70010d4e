# The pre-grasp form of sphere.yaml (the benchmark's goal until 2026-12-18): the same scene and
# start convention, with an open-hand pre-grasp as the goal instead of a grasp. Kept for the
# comparison in README.md ("Pre-grasp goals") and for tests that pin its seeds; not one of the six.
#
# Approach task (thesis ch.7, issue 4): Move among posts to a preshape for the can with the wrist orientation constraint (thesis Table 7.4), SPHERE strategy
#
# The goal is given directly, so the plan stage runs without the solve stage: a pre-grasp with
# the hand open (the PIPs at 5 deg, 1 deg above their lower limit; thumb opposed at thumb.base 0) and the palm
# pose in the object frame (palm frame of specs/hands/sah.yaml: x out of the grasping face,
# z towards the finger bases). It was found by a sweep like tests/planner/scene_test.cpp's
# (the palm's grasping face towards the object from 60 deg above, sphere0); the arm's IK branch
# is chosen by the planner (collision-free, nearest to the start). The start is the same
# palm pose moved back along the palm's -x and up, with the hand half-relaxed.
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.sphere_pregrasp
description: "Move among posts to a preshape for the can with the wrist orientation constraint (thesis Table 7.4), SPHERE strategy"
units: {length: mm, angle: deg}   # the plan block: joint angles in degrees, the palm in millimetres
hand: hands/sah.yaml
object: objects/can.yaml
contacts:
  - {hand: thumb.tip, object: side.q1}
stages:
  plan:
    strategy: sphere
    seed: 1
    max_time: 10
    samples: 100000          # N of Algorithm 7.4 (Table 7.1 starts at 1000; meant never to bind before max_time)
    start: {arm: [-41.4755, 7.5747, 40.4005, 97.7393, 98.4989, -77.3993], hand: {thumb.base: 20, index.mcp.flexion: 20, middle.mcp.flexion: 20, ring.mcp.flexion: 20, index.pip: 20, middle.pip: 20, ring.pip: 20, thumb.mcp.flexion: 10, thumb.pip: 10}}
    goal:
      hand: {thumb.base: 0, index.pip: 5, middle.pip: 5, ring.pip: 5, thumb.pip: 5}
      palm: {position: [-106, -54.2707, 173.001], rpy: [90, 120, 150]}
arm: arms/tx90.yaml
scene: scenes/sphere.yaml
