kind: object
name: block
units: {length: mm, angle: deg}
parameters: {size: 10, gap: 0}
patches:
  - name: top
    degree: [1, 1]
    control_points:
      - [[0, 0, 10], [0, "${size / gap}", 10]]
      - [[10, 0, 10], [10, 10, 10]]
