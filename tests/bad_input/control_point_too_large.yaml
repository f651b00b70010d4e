# 1e200 is a finite number, but a patch's equations hold its coordinates up to the fourth power:
# a coordinate beyond 1e6 mm is an error at the value, not a "vanishing" normal.
kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - name: top
    degree: [1, 1]
    control_points:
      - [[0, 0, 0], [1e200, 0, 1]]
      - [[0, 1e200, 0], [1, 1, 1]]
