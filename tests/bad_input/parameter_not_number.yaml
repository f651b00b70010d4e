kind: object
name: block
units: {length: mm, angle: deg}
parameters: {size: {x: 10, y: 20}}
patches:
  - name: top
    degree: [1, 1]
    control_points:
      - [[0, 0, 10], [0, "${2 * size}", 10]]
      - [[10, 0, 10], [10, 10, 10]]
