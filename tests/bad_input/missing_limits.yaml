kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, finger]
joints:
  - name: knuckle
    type: prismatic
    parent: palm
    child: finger
    axis: [0, 0, 1]
