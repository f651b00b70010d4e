kind: object
name: rod
units: {length: mm, angle: deg}
patches:
  - name: edge
    degree: [1, 0]
    control_points:
      - [[0, 0, 0]]
      - [[0, 0, 0]]
