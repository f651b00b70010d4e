kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top, region: {s: [0.5, 1.5], t: [0, 1]}}
