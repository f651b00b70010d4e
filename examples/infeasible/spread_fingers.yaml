# Infeasible on purpose: index and ring fingertips on two pads 400 mm apart; their bases are
# 80 mm apart and each finger is under 130 mm long.
kind: task
name: infeasible.spread_fingers
description: index and ring fingertips on two pads 400 mm apart
units: {length: mm, angle: deg}
hand: ../../specs/hands/sah.yaml
object:
  name: two_pads
  patches:
    - name: pad_a
      degree: [1, 1]
      control_points:          # y = -200 face, normal -y
        - [[-10, -200, -10], [-10, -200, 10]]
        - [[10, -200, -10], [10, -200, 10]]
    - name: pad_b
      degree: [1, 1]
      control_points:          # y = +200 face, normal +y
        - [[-10, 200, -10], [10, 200, -10]]
        - [[-10, 200, 10], [10, 200, 10]]
contacts:
  - {hand: index.tip, object: pad_a}
  - {hand: ring.tip, object: pad_b}
stages:
  solve: {sigma: 0.1, order: depth_first}
