# Thesis sec. 4.4.2, SA hand and a can (Figs. 4.10-4.11): three fingers; the thumb is restricted
# to a line along the can (removing the axial symmetry), index and middle fingers may touch the
# same large cylindrical patch (here the half of the wall facing away from the thumb's line).
# The thesis's fingertip contacts are points; the SA hand's fingertip pads are used instead.
# Its hand has all 13 joints independent (88 equations in 101 variables), hence no couplings;
# with the contacts, 128 equations in 136 variables: a feasible-grasp manifold of dimension
# t = 8, reduced to k = 2 by postural synergies (computed from human grasp data in the thesis).
kind: task
name: synergy.can
description: "Grasp a drink can with thumb, index and middle fingertips, the thumb on a line along the can; optimise over the grasps reachable with two postural synergies."
hand: {use: hands/sah.yaml, override: {couplings: []}}
object: objects/can.yaml
contacts:
  - {hand: thumb.tip, object: side.line}
  - {hand: index.tip, object: side.wrap}
  - {hand: middle.tip, object: side.wrap}
quality:
  # The thesis optimises each index on its own: force closure (Fig. 4.10, mu = 1, 8 cone
  # generators; this block) and manipulability (Fig. 4.11: weights 0 and 1 instead).
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0, weight: 1}
    - {index: manipulability, threshold: 0, weight: 0}
stages:
  solve: {sigma: 0.1, order: depth_first}           # an initial grasp
  optimize: {synergies: 2, atlas_radius: 1, epsilon: 0.5}   # k = 2; the thesis got 4900 charts
