# Approach task (thesis ch.7, issue 4): Reach a grasp of the T-shaped object in a cluttered scene (thesis Fig. 7.6, problem 4)
#
# The goal is given directly, so the plan stage runs without the solve stage. It is a grasp
# "very close to realizing contact" (thesis sec. 1, "Approach Path"): a wrap, each finger closed
# until it came within 3 mm of the object (or to its joint limit), so that the hand must open
# around the object on the way in (the goal's hand carried 60 mm back along the palm's -x
# collides). The palm pose is in the object frame (palm frame of specs/hands/sah.yaml: x out of
# the grasping face, z towards the finger bases). It was found by a sweep of wraps: the
# crossbar's axis (the object's y) at (40, 0, 165) mm in the palm frame, the palm's x towards it
# from 60 deg above the horizontal, the palm's y along the crossbar: the fingers close over it;
# then each finger's MCP flexion and then its PIP raised in 1-deg steps until the finger came
# within 3 mm of the object (ApproachTask.GraspGoalsAreNearContactAndCaged checks the result;
# the pre-grasp this replaced is t_shape_pregrasp.yaml). The arm's IK branch is chosen by the
# planner (collision-free, nearest to the start). The start is the goal's arm configuration
# turned 25 deg to the left about axis 1, with the hand closed (fingers at 50 deg, thumb base
# 60).
# The contact below only makes this a valid task for the compiler; the plan stage ignores it.
kind: task
name: approach.t_shape
description: "Reach a grasp of the T-shaped object in a cluttered scene (thesis Fig. 7.6, problem 4)"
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
    start: {arm: [19.0769, 1.1865, 94.1826, 12.0906, 25.2563, -13.9338], hand: {thumb.base: 60, index.mcp.flexion: 50, middle.mcp.flexion: 50, ring.mcp.flexion: 50, index.pip: 50, middle.pip: 50, ring.pip: 50, thumb.mcp.flexion: 30, thumb.pip: 30}}
    goal:
      hand: {index.mcp.flexion: 7, index.pip: 62, middle.mcp.flexion: 7, middle.pip: 54, ring.mcp.flexion: 7, ring.pip: 62, thumb.base: 0, thumb.mcp.flexion: 0, thumb.pip: 4}
      palm: {position: [-122.8942, 0, 297.1410], rpy: [-180, 60, 180]}
arm: arms/tx90.yaml
scene: scenes/t_shape.yaml
