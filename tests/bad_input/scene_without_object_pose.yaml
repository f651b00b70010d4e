kind: scene
name: table
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
obstacles:
  - {box: [800, 1200, 30], pose: {position: [900, 0, 485]}}
