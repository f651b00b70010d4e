kind: hand
name: mini
units: {length: mm, angle: deg}
root: plam
links: [palm, finger]
joints:
  - {name: knuckle, type: revolute, parent: palm, child: finger, axis: [0, 1, 0], limits: [0, 90]}
