kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - name: top
    degree: [1, 1]
    control_points: [[[0, 0, 10], [0, 10, 10]], [[10, 0, 10], [10, 10, 10]]]
collision:
  - {mesh: support}
