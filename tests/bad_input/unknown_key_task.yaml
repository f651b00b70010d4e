kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contact:
  - {hand: finger.tip, object: block.top}
