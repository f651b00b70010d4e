# The u = 0 edge collapses to a point, so p_v, and with it p_u x p_v, vanishes there.
kind: object
name: cone
units: {length: mm, angle: deg}
patches:
  - name: tip
    degree: [1, 1]
    control_points:
      - [[0, 0, 0], [0, 0, 0]]
      - [[10, -5, 0], [10, 5, 0]]
