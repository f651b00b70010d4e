kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: block.top, object: finger.tip}
