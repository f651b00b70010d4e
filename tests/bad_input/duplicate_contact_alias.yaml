kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - &c {hand: finger.tip, object: block.top}
  - *c
