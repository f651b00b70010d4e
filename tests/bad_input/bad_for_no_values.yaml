kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - for: {i: {values: []}}
    item: {hand: finger.tip, object: block.top}
