kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, finger]
joints:
  - name: knuckle
    type: revolute
    parent: palm
    child: finger
    limits: [0, 90]
