kind: object
name: block
units: {length: mm, angle: deg}
parameters: {w: 3}
patches:
  - name: top
    degree: [0, 0]
    control_points: [[[0, ${w}, 0]]]
