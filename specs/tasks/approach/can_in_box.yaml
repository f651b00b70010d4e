# Approach task (thesis ch.7, issue 4): Reach a grasp of the can in an open box (thesis Fig. 7.6, problem 2)
#
# The goal is given directly, so the plan stage runs without the solve stage. It is a grasp
# "very close to realizing contact" (thesis sec. 1, "Approach Path"): a wrap, each finger closed
# until it came within 3 mm of the object (or to its joint limit), so that the hand must open
# around the object on the way in (the goal's hand carried 60 mm back along the palm's -x
# collides). The palm pose is in the object frame (palm frame of specs/hands/sah.yaml: x out of
# the grasping face, z towards the finger bases). It was found by a sweep of wraps: the can's
# axis at (44, 0, 155) mm in the palm frame, 115 mm above the can's foot (the box's walls end at
# 110), the palm's x towards it from 15 deg off the line to the arm's base, the palm's y against
# the axis turned 45 deg about x: the fingers reach down into the box; then each finger's MCP
# flexion and then its PIP raised in 1-deg steps until the finger came within 3 mm of the object
# (ApproachTask.GraspGoalsAreNearContactAndCaged checks the result; the pre-grasp this replaced
# is can_in_box_pregrasp.yaml). The arm's IK branch is chosen by the planner (collision-free,
# nearest to the start). The start is the goal's arm configuration turned 25 deg to the left
# about axis 1, with the hand half-relaxed.
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.can_in_box
description: "Reach a grasp of the can in an open box (thesis Fig. 7.6, problem 2)"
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
    start: {arm: [3.6218, 21.9725, 75.4093, 44.6512, 89.2582, 170.2839], hand: {thumb.base: 20, index.mcp.flexion: 20, middle.mcp.flexion: 20, ring.mcp.flexion: 20, index.pip: 20, middle.pip: 20, ring.pip: 20, thumb.mcp.flexion: 10, thumb.pip: 10}}
    goal:
      hand: {index.mcp.flexion: 2, index.pip: 20, middle.mcp.flexion: 7, middle.pip: 52, ring.mcp.flexion: 74, ring.pip: 74, thumb.base: 0, thumb.mcp.flexion: 30, thumb.pip: 4}
      palm: {position: [-70.8677, -94.4789, 224.6016], rpy: [45, 180, 165]}
arm: arms/tx90.yaml
scene: scenes/can_in_box.yaml
