kind: scene
name: table
units: {length: mm, angle: deg}
object_pose: {position: [700, 0, 500]}
obstacles:
  - {sphere: {radius: 30, center: [0, 0, 0]}}
