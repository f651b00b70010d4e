kind: hand
name: mini
units: {length: mm, angle: deg}
links: [palm]
collision:
  - {link: palm, box: [40, -110, 150]}
