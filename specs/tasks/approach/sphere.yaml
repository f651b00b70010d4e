# Approach task (thesis ch.7, issue 4): Move among posts to a grasp of the can with the wrist orientation constraint (thesis Table 7.4), SPHERE strategy
#
# The goal is given directly, so the plan stage runs without the solve stage. It is a grasp
# "very close to realizing contact" (thesis sec. 1, "Approach Path"): a wrap, each finger closed
# until it came within 3 mm of the object (or to its joint limit), so that the hand must open
# around the object on the way in (the goal's hand carried 60 mm back along the palm's -x
# collides). The palm pose is in the object frame (palm frame of specs/hands/sah.yaml: x out of
# the grasping face, z towards the finger bases). It was found by a sweep of wraps: the can's
# axis at (56, 0, 150) mm in the palm frame, 70 mm above the can's foot, the palm's x towards it
# from 15 deg off the line to the arm's base, the palm's y against the axis turned 15 deg; then
# each finger's MCP flexion and then its PIP raised in 1-deg steps until the finger came within
# 3 mm of the object (ApproachTask.GraspGoalsAreNearContactAndCaged checks the result; the
# pre-grasp this replaced is sphere_pregrasp.yaml). The arm's IK branch is chosen by the planner
# (collision-free, nearest to the start). The start is the goal's arm configuration turned 45
# deg to the right about axis 1, with the hand half-relaxed.
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.sphere
description: "Move among posts to a grasp of the can with the wrist orientation constraint (thesis Table 7.4), SPHERE strategy"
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
    start: {arm: [-87.2418, 25.1059, 95.9708, 69.8043, 94.0142, 146.3229], hand: {thumb.base: 20, index.mcp.flexion: 20, middle.mcp.flexion: 20, ring.mcp.flexion: 20, index.pip: 20, middle.pip: 20, ring.pip: 20, thumb.mcp.flexion: 10, thumb.pip: 10}}
    goal:
      hand: {index.mcp.flexion: 27, index.pip: 45, middle.mcp.flexion: 35, middle.pip: 47, ring.mcp.flexion: 45, ring.pip: 47, thumb.base: 0, thumb.mcp.flexion: 16, thumb.pip: 19}
      palm: {position: [-117.4567, -101.6499, 108.8229], rpy: [75, 180, 152.0054]}
arm: arms/tx90.yaml
scene: scenes/sphere.yaml
