kind: hand
name: mini
units: {length: m, angle: deg}
links: [palm, finger]
joints:
  - {name: knuckle, type: revolute, parent: palm, child: finger, point: [0, 0, 1e306], axis: [0, 1, 0], limits: [0, 90]}
