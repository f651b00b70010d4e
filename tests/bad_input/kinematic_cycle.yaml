kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, a, b]
joints:
  - {name: ab, type: revolute, parent: a, child: b, axis: [0, 1, 0], limits: [0, 90]}
  - {name: ba, type: revolute, parent: b, child: a, axis: [0, 1, 0], limits: [0, 90]}
