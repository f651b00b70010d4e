kind: scene
name: table
units: {length: mm, angle: deg}
object_pose:
  position: [0, 0, 700]
  rotation: [[1, 0, 0], [0, 2, 0], [0, 0, 1]]
