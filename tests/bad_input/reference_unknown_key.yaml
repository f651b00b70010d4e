kind: task
name: touch
hand: {use: support/hand.yaml, overide: {name: other}}
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
