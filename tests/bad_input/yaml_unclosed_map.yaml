kind: scene
name: table
units: {length: mm, angle: deg}
object_pose: {position: [0, 0, 700], rpy: [0, 0, 90]
arm_base: {position: [0, 0, 0]}
