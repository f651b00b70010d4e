# A valid two-link hand with one universal joint, for the override cases.
kind: hand
name: knuckled
units: {length: mm, angle: deg}
root: palm
links: [palm, finger]
joints:
  - name: knuckle
    type: universal
    parent: palm
    child: finger
    point: [0, 0, 50]
    axis: [1, 0, 0]
    child_axis: [0, 1, 0]
    angles:
      - {name: abduction, limits: [-15, 15]}
      - {name: flexion, limits: [0, 90]}
patches:
  - name: finger.tip
    link: finger
    degree: [1, 1]
    control_points:
      - [[0, -5, 0], [0, 5, 0]]
      - [[20, -5, 0], [20, 5, 0]]
