# The pre-grasp form of cans_on_shelf.yaml (the benchmark's goal until 2026-12-18): the same scene and
# start convention, with an open-hand pre-grasp as the goal instead of a grasp. Kept for the
# comparison in README.md ("Pre-grasp goals") and for tests that pin its seeds; not one of the six.
#
# Approach task (thesis ch.7, issue 4): Reach a pre-grasp of the can on a shelf behind a T-shaped post (thesis Fig. 7.6, problem 3)
#
# The goal is given directly, so the plan stage runs without the solve stage: a pre-grasp with
# the hand open (the PIPs at 5 deg, 1 deg above their lower limit; thumb opposed at thumb.base 0) and the palm
# pose in the object frame (palm frame of specs/hands/sah.yaml: x out of the grasping face,
# z towards the finger bases). It was found by a sweep like tests/planner/scene_test.cpp's
# (the palm's grasping face towards the object from 60 deg above, cans_on_shelf0); the arm's IK branch
# is chosen by the planner (collision-free, nearest to the start). The start is the same
# palm pose moved back along the palm's -x (400 mm, out of the shelf), the hand nearly open.
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.cans_on_shelf_pregrasp
description: "Reach a pre-grasp of the can on a shelf behind a T-shaped post (thesis Fig. 7.6, problem 3)"
units: {length: mm, angle: deg}   # the plan block: joint angles in degrees, the palm in millimetres
hand: hands/sah.yaml
object: objects/can.yaml
contacts:
  - {hand: thumb.tip, object: side.q1}
stages:
  plan:
    strategy: linear
    seed: 1
    max_time: 10
    samples: 100000          # N of Algorithm 7.4 (Table 7.1 starts at 1000; meant never to bind before max_time)
    start: {arm: [-3.56902, -6.71721, 80.2703, 75.9702, 50.6066, -98.5087], hand: {thumb.base: 20, index.pip: 10, middle.pip: 10, ring.pip: 10, thumb.pip: 10}}
    goal:
      hand: {thumb.base: 0, index.pip: 5, middle.pip: 5, ring.pip: 5, thumb.pip: 5}
      palm: {position: [-116.435, -24.9865, 173.001], rpy: [90, 120, 135]}
arm: arms/tx90.yaml
scene: scenes/cans_on_shelf.yaml
