kind: task
name: touch
hand: support
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
