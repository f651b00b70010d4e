kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - name: top
    degree: [13, 1]
    control_points: []
