kind: object
name: block
units: {length: mm, angle: deg}
parameters: {big: 1e300}
patches:
  - name: top
    degree: [1, 1]
    control_points:
      - [[0, 0, 10], [0, "${big * big}", 10]]
      - [[10, 0, 10], [10, 10, 10]]
