kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, a, b]
joints:
  - {name: knuckle, type: revolute, parent: palm, child: a, axis: [0, 1, 0], limits: [0, 90]}
  - {name: knuckle, type: revolute, parent: a, child: b, axis: [0, 1, 0], limits: [0, 90]}
