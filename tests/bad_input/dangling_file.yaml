kind: task
name: touch
hand: support/hadn.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
