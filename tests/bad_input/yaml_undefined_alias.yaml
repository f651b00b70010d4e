kind: scene
name: table
units: {length: mm, angle: deg}
object_pose: *table_pose
