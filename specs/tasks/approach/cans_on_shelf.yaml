# Approach task (thesis ch.7, issue 4): Reach a grasp of the can on a shelf behind a T-shaped post (thesis Fig. 7.6, problem 3)
#
# The goal is given directly, so the plan stage runs without the solve stage. It is a grasp
# "very close to realizing contact" (thesis sec. 1, "Approach Path"): a wrap, each finger closed
# until it came within 3 mm of the object (or to its joint limit), so that the hand must open
# around the object on the way in (the goal's hand carried 60 mm back along the palm's -x
# collides). The palm pose is in the object frame (palm frame of specs/hands/sah.yaml: x out of
# the grasping face, z towards the finger bases). It was found by a sweep of wraps: the can's
# axis at (48, 0, 165) mm in the palm frame, 70 mm above the can's foot, the palm's x towards it
# from 15 deg off the line to the arm's base, the palm's y along the axis turned 15 deg; then
# each finger's MCP flexion and then its PIP raised in 1-deg steps until the finger came within
# 3 mm of the object (ApproachTask.GraspGoalsAreNearContactAndCaged checks the result; the
# pre-grasp this replaced is cans_on_shelf_pregrasp.yaml). The arm's IK branch is chosen by the
# planner (collision-free, nearest to the start). The start is the goal's arm configuration
# turned 45 deg to the left about axis 1 (out of the shelf, past its side panel), the hand
# nearly open.
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.cans_on_shelf
description: "Reach a grasp of the can on a shelf behind a T-shaped post (thesis Fig. 7.6, problem 3)"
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
    start: {arm: [63.1841, 36.3277, 77.6994, -75.0100, 86.7680, -155.9790], hand: {thumb.base: 20, index.pip: 10, middle.pip: 10, ring.pip: 10, thumb.pip: 10}}
    goal:
      hand: {index.mcp.flexion: 19, index.pip: 56, middle.mcp.flexion: 13, middle.pip: 52, ring.mcp.flexion: 10, ring.pip: 46, thumb.base: 0, thumb.mcp.flexion: 24, thumb.pip: 19}
      palm: {position: [-87.6144, 141.5238, 112.7051], rpy: [105, 0, 15]}
arm: arms/tx90.yaml
scene: scenes/cans_on_shelf.yaml
