kind: task
name: touch
hand: {use: support/task.yaml}
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
