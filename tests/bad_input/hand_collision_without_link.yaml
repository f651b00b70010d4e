kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm]
collision:
  - {box: [40, 110, 150]}
