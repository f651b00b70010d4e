kind: task
name: touch
hand: support/object.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
