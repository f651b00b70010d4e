kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm, finger]
joints:
  - name: knuckle
    type: universal
    parent: palm
    child: finger
    axis: [1, 0, 0]
    child_axis: [0, 1, 0]
    angles:
      - {name: flexion, limits: [-15, 15]}
      - {name: flexion, limits: [0, 90]}
