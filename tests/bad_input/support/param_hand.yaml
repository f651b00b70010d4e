# A valid template hand: one parameter, the finger length.
kind: hand
name: param_mini
units: {length: mm, angle: deg}
parameters: {finger_length: 20}
links: [palm, finger]
joints:
  - {name: knuckle, type: revolute, parent: palm, child: finger, point: [0, 0, 50], axis: [0, 1, 0], limits: [0, 90]}
patches:
  - name: finger.tip
    link: finger
    degree: [1, 1]
    control_points:
      - [[0, -5, 0], [0, 5, 0]]
      - [["${finger_length}", -5, 0], ["${finger_length}", 5, 0]]
