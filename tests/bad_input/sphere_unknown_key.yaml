kind: scene
name: table
units: {length: mm, angle: deg}
obstacles:
  - {sphere: {radius: 30, center: [0, 0, 0]}}
