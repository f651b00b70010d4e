# Thesis sec. 4.4.2, SA hand and a jeweller's screwdriver (Figs. 4.10-4.12): the index fingertip
# presses the flat head (the swivel cap), the thumb is limited to a line along the body, and
# the third finger touches the body anywhere. In the thesis that third contact is a curve on
# the side of the middle finger's last phalanx; the SA hand spec has only fingertip pads
# (hands/sah.yaml), so the middle fingertip pad is used.
# All 13 joints independent; with the contacts 131 equations in 141 variables, t = 10, reduced
# to k = 2 with postural synergies.
kind: task
name: synergy.screwdriver
description: "Hold a jeweller's screwdriver: index on the swivel cap, thumb along the handle, middle finger on the handle; best manipulability among grasps with force closure at least 0.675."
hand: {use: hands/sah.yaml, override: {couplings: []}}
object: objects/screwdriver.yaml
contacts:
  - {hand: index.tip, object: cap.top}
  - {hand: thumb.tip, object: handle.line}
  - {hand: middle.tip, object: handle.wrap}
quality:
  # Fig. 4.12: serial combination, l = (0.675, 0), w = (0, 1).
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.675, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
  optimize: {synergies: 2, atlas_radius: 1, epsilon: 0.5}   # k = 2; the thesis got 4800 charts
