# Thesis sec. 4.4.1 (Figs. 4.6-4.9): the planar three-finger hand (two phalanges per finger)
# holding an object made of circles, each fingertip on a circular arc. The feasible-grasp set
# has dimension t = 3; one linear synergy constraint (from random hand configurations in the
# thesis) reduces it to k = 2. The arcs are extruded along z (objects/circles.yaml), which adds
# freedoms along z that the planar problem does not have.
# Fig. 4.9: serial combination of force closure (mu = 1: 45-deg cones, two edges each in the
# plane) and manipulability (inverse condition number), l = (0.2, 0), w = (0, 1).
kind: task
name: planar.circles
description: "Planar three-finger hand: each fingertip on a circular arc of the object; best manipulability among grasps with force closure at least 0.2."
hand: hands/planar3.yaml
object: objects/circles.yaml
contacts:
  - {hand: f1.tip, object: arc1}
  - {hand: f2.tip, object: arc2}
  - {hand: f3.tip, object: arc3}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 2}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
  optimize: {synergies: 2, atlas_radius: 0.125, epsilon: 0.4}   # the thesis: 750 charts
