# Infeasible on purpose: the palm must touch one end of a 700 mm beam and the index fingertip
# the other end; no finger reaches 700 mm from the palm.
kind: task
name: infeasible.palm_and_tip_apart
description: palm on one end of a long beam, index fingertip on the other
units: {length: mm, angle: deg}
hand: ../../specs/hands/sah.yaml
object:
  name: long_beam
  patches:
    - name: near_end
      degree: [1, 1]
      control_points:          # z = 0 face, normal -z
        - [[-15, -15, 0], [15, -15, 0]]
        - [[-15, 15, 0], [15, 15, 0]]
    - name: far_end
      degree: [1, 1]
      control_points:          # z = 700 face, normal +z
        - [[-15, -15, 700], [-15, 15, 700]]
        - [[15, -15, 700], [15, 15, 700]]
contacts:
  - {hand: palm.center, object: near_end}
  - {hand: index.tip, object: far_end}
stages:
  solve: {sigma: 0.1, order: depth_first}
