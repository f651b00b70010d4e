# A small, valid object shared by the bad-input cases.
kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - name: block.top
    degree: [1, 1]
    control_points:
      - [[0, 0, 10], [0, 10, 10]]
      - [[10, 0, 10], [10, 10, 10]]
  - name: block.side
    degree: [1, 1]
    control_points:
      - [[0, 0, 0], [0, 0, 10]]
      - [[10, 0, 0], [10, 0, 10]]
collision:
  - {box: [10, 10, 10], pose: {position: [5, 5, 5]}}
