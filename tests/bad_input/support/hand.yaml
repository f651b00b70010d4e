# A small, valid two-link hand shared by the bad-input cases.
kind: hand
name: mini
units: {length: mm, angle: deg}
root: palm
links: [palm, finger]
joints:
  - name: knuckle
    type: revolute
    parent: palm
    child: finger
    point: [0, 0, 50]
    axis: [0, 1, 0]
    limits: [0, 90]
patches:
  - name: finger.tip
    link: finger
    degree: [1, 1]
    control_points:
      - [[0, -5, 0], [0, 5, 0]]
      - [[20, -5, 0], [20, 5, 0]]
  - name: palm.face
    link: palm
    degree: [1, 1]
    control_points:
      - [[10, -20, 10], [10, 20, 10]]
      - [[10, -20, 40], [10, 20, 40]]
collision:
  - {link: palm, box: [20, 40, 50], pose: {position: [20, 0, 25]}}
  - {link: finger, capsule: {radius: 4, length: 20}, pose: {position: [10, 0, -4], rpy: [0, 90, 0]}}
