# A short name is a near miss too: 'rr' of 'r' (one letter of two kept).
kind: object
name: block
units: {length: mm, angle: deg}
parameters: {r: 10, w: 4}
patches:
  - name: top
    degree: [1, 1]
    control_points:
      - [[0, 0, 10], [0, "${rr}", 10]]
      - [[10, 0, 10], [10, 10, 10]]
