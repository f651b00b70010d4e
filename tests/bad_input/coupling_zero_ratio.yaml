kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, a, b]
joints:
  - {name: pip, type: revolute, parent: palm, child: a, axis: [0, 1, 0], limits: [0, 90]}
  - {name: dip, type: revolute, parent: a, child: b, axis: [0, 1, 0], limits: [0, 90]}
couplings:
  - {leader: pip, follower: dip, ratio: 0}
