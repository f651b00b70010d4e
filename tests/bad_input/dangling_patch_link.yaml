kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, finger]
joints:
  - {name: knuckle, type: revolute, parent: palm, child: finger, axis: [0, 1, 0], limits: [0, 90]}
patches:
  - name: finger.tip
    link: fingr
    degree: [1, 1]
    control_points:
      - [[0, -5, 0], [0, 5, 0]]
      - [[20, -5, 0], [20, 5, 0]]
