kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
---
kind: task
name: touch.again
hand: support/hand.yaml
