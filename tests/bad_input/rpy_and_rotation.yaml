kind: scene
name: table
units: {length: mm, angle: deg}
object_pose: {position: [700, 0, 500]}
arm_base:
  position: [0, 0, 0]
  rpy: [0, 0, 90]
  rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
